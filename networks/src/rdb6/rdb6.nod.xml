<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb6: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-88.55,-228.17,220.92,123.42" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.79151402289521 +lon_0=11.37743667580125 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j6" x="-8.51" y="-22.03" type="priority" />
    <node id="j16" x="-7.85" y="-42.29" type="priority" />
    <node id="j17" x="9.55" y="71.51" type="priority" />
    <node id="j7" x="4.00" y="27.36" type="priority" />
    <node id="j8" x="220.92" y="-179.08" type="priority" />
    <node id="j9" x="18.55" y="-10.51" type="priority" />
    <node id="j10" x="0.91" y="27.97" type="priority" />
    <node id="j0" x="-31.56" y="21.41" type="priority" />
    <node id="j11" x="-88.55" y="67.56" type="priority" />
    <node id="j12" x="20.39" y="-7.30" type="priority" />
    <node id="j13" x="-32.04" y="17.40" type="priority" />
    <node id="j14" x="-57.93" y="41.29" type="priority" />
    <node id="j1" x="-25.85" y="13.12" type="priority" />
    <node id="j15" x="37.42" y="-27.71" type="priority" />
    <node id="j2" x="19.18" y="123.42" type="priority" />
    <node id="j3" x="-46.23" y="-228.17" type="priority" />
    <node id="j4" x="-23.99" y="16.23" type="priority" />
    <node id="j5" x="-6.31" y="-26.31" type="priority" />
    <node id="ring0" x="7.08" y="15.87" type="priority" />
    <node id="ring1" x="-5.62" y="18.45" type="priority" />
    <node id="ring2" x="-12.43" y="15.39" type="priority" />
    <node id="ring3" x="-18.86" y="4.74" type="priority" />
    <node id="ring4" x="-11.18" y="-12.20" type="priority" />
    <node id="ring5" x="0.16" y="-14.54" type="priority" />
    <node id="ring6" x="8.73" y="-10.55" type="priority" />
    <node id="ring7" x="14.40" y="1.28" type="priority" />
</nodes>
