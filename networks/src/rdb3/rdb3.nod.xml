<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb3: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-49.79,-68.85,50.57,27.14" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.394037927318 +lon_0=10.73642971457371 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j5" x="-44.11" y="-13.18" type="priority" />
    <node id="j0" x="7.36" y="3.02" type="priority" />
    <node id="j6" x="8.09" y="0.31" type="priority" />
    <node id="j7" x="-28.70" y="14.69" type="priority" />
    <node id="j8" x="-30.48" y="16.64" type="priority" />
    <node id="j9" x="-9.18" y="-25.18" type="priority" />
    <node id="j10" x="-11.34" y="-27.76" type="priority" />
    <node id="j11" x="-5.87" y="-49.12" type="priority" />
    <node id="j1" x="-49.79" y="-14.70" type="priority" />
    <node id="j12" x="23.23" y="5.90" type="priority" />
    <node id="j13" x="-43.22" y="25.45" type="dead_end" />
    <node id="j2" x="50.57" y="15.34" type="priority" />
    <node id="j3" x="-0.84" y="-68.85" type="priority" />
    <node id="j4" x="-30.60" y="12.77" type="priority" />
    <node id="j14" x="-39.84" y="28.47" type="dead_end" />
    <node id="ring0" x="-4.24" y="4.48" type="priority" />
    <node id="ring1" x="-18.47" y="9.60" type="priority" />
    <node id="ring2" x="-27.32" y="3.19" type="priority" />
    <node id="ring3" x="-29.26" y="-5.56" type="priority" />
    <node id="ring4" x="-26.14" y="-12.95" type="priority" />
    <node id="ring5" x="-17.48" y="-17.88" type="priority" />
    <node id="ring6" x="-7.04" y="-15.32" type="priority" />
    <node id="ring7" x="-1.59" y="-6.67" type="priority" />
</nodes>
