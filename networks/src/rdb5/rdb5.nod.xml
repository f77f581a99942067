<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb5: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-91.57,-95.76,87.70,66.31" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.39882446149754 +lon_0=10.72527927814298 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j4" x="10.75" y="-29.57" type="priority" />
    <node id="j12" x="50.13" y="16.92" z="0.10" type="priority" />
    <node id="j13" x="-14.98" y="38.90" type="priority" />
    <node id="j14" x="24.36" y="-58.50" type="priority" />
    <node id="j15" x="-46.57" y="-25.41" z="0.07" type="priority" />
    <node id="j5" x="25.70" y="4.17" z="0.10" type="priority" />
    <node id="j6" x="-21.29" y="-14.51" z="0.07" type="priority" />
    <node id="j7" x="-20.36" y="-16.59" z="0.07" type="priority" />
    <node id="j8" x="24.61" y="6.53" z="0.10" type="priority" />
    <node id="j9" x="87.70" y="34.69" z="0.10" type="priority" />
    <node id="j10" x="41.48" y="-95.76" type="priority" />
    <node id="j11" x="-91.57" y="-43.18" z="0.07" type="priority" />
    <node id="j0" x="-8.07" y="17.16" type="priority" />
    <node id="j1" x="-5.93" y="18.00" type="priority" />
    <node id="j2" x="-25.94" y="66.31" type="priority" />
    <node id="j3" x="13.15" y="-28.38" type="priority" />
    <node id="ring0" x="5.54" y="2.77" type="priority" />
    <node id="ring1" x="-6.31" y="-2.80" type="priority" />
    <node id="ring2" x="-0.74" y="-14.62" type="priority" />
    <node id="ring3" x="11.09" y="-9.08" type="priority" />
</nodes>
