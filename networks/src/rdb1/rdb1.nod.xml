<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb1: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-28.65,-32.68,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j3" x="-22.55" y="52.75" z="0.15" type="priority" />
    <node id="j4" x="-10.52" y="-20.48" type="priority" />
    <node id="j5" x="-8.44" y="19.03" z="0.15" type="priority" />
    <node id="j6" x="27.00" y="1.24" z="0.18" type="priority" />
    <node id="j7" x="-12.86" y="-19.14" z="0.01" type="priority" />
    <node id="j8" x="81.78" y="20.46" z="0.15" type="priority" />
    <node id="j9" x="-5.01" y="18.39" z="0.16" type="priority" />
    <node id="j10" x="25.29" y="-1.82" z="0.15" type="priority" />
    <node id="j11" x="31.41" y="-0.52" z="0.15" type="priority" />
    <node id="j12" x="-4.17" y="-32.60" type="dead_end" />
    <node id="j13" x="-13.00" y="31.58" z="0.16" type="priority" />
    <node id="j14" x="-22.01" y="-36.90" z="0.01" type="dead_end" />
    <node id="j0" x="7.66" y="-23.65" type="priority" />
    <node id="j1" x="87.29" y="-32.68" z="0.15" type="dead_end" />
    <node id="j16" x="49.50" y="6.62" z="0.16" type="priority" />
    <node id="j2" x="68.38" y="-1.52" z="0.15" type="priority" />
    <node id="j15" x="-24.96" y="-34.28" type="dead_end" />
    <node id="ring0" x="15.41" y="4.54" type="priority" />
    <node id="ring1" x="2.64" y="11.92" type="priority" />
    <node id="ring2" x="-7.57" y="6.36" type="priority" />
    <node id="ring3" x="-8.41" y="-8.16" type="priority" />
    <node id="ring4" x="-0.75" y="-14.42" type="priority" />
    <node id="ring5" x="10.28" y="-13.15" type="priority" />
    <node id="ring6" x="15.85" y="-6.70" type="priority" />
</nodes>
