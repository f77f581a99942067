<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb7: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j14" x="-44.86" y="12.44" z="0.14" type="priority" />
    <node id="j15" x="6.81" y="-54.69" z="0.07" type="priority" />
    <node id="j5" x="1.37" y="28.95" z="0.15" type="priority" />
    <node id="j6" x="6.14" y="-23.77" type="priority" />
    <node id="j7" x="3.86" y="-31.72" type="priority" />
    <node id="j8" x="-72.75" y="531.77" z="0.15" type="priority" />
    <node id="j9" x="486.54" y="-134.56" z="0.14" type="priority" />
    <node id="j10" x="81.89" y="-22.90" z="0.14" type="priority" />
    <node id="j11" x="-73.24" y="22.21" z="0.14" type="priority" />
    <node id="j0" x="-1.63" y="26.11" z="0.15" type="priority" />
    <node id="j12" x="45.00" y="-11.57" z="0.14" type="priority" />
    <node id="j13" x="-2.42" y="49.27" z="0.15" type="priority" />
    <node id="j1" x="-25.70" y="8.90" z="0.14" type="priority" />
    <node id="j2" x="29.78" y="-6.52" z="0.14" type="priority" />
    <node id="j3" x="-26.35" y="5.99" z="0.14" type="priority" />
    <node id="j4" x="54.91" y="-662.26" z="0.14" type="priority" />
    <node id="ring0" x="19.05" y="0.51" type="priority" />
    <node id="ring1" x="7.18" y="15.51" type="priority" />
    <node id="ring2" x="-4.14" y="14.93" type="priority" />
    <node id="ring3" x="-11.34" y="9.15" type="priority" />
    <node id="ring4" x="-14.38" y="-1.74" type="priority" />
    <node id="ring5" x="-1.84" y="-16.74" type="priority" />
    <node id="ring6" x="8.56" y="-16.07" type="priority" />
    <node id="ring7" x="16.11" y="-10.04" type="priority" />
</nodes>
