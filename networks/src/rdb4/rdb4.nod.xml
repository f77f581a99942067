<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb4: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-42.22,-74.67,76.68,73.55" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.42175972920298 +lon_0=10.83009199220038 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j5" x="9.83" y="-74.67" z="0.06" type="priority" />
    <node id="j6" x="76.68" y="6.43" z="0.14" type="priority" />
    <node id="j7" x="0.11" y="31.49" z="0.14" type="priority" />
    <node id="j0" x="-11.59" y="73.55" z="0.13" type="priority" />
    <node id="j8" x="5.87" y="-26.03" z="0.06" type="priority" />
    <node id="j1" x="60.37" y="5.31" z="0.14" type="priority" />
    <node id="j9" x="-24.47" y="0.66" z="0.12" type="priority" />
    <node id="j2" x="-42.22" y="-0.27" z="0.12" type="priority" />
    <node id="j4" x="36.77" y="3.42" z="0.14" type="priority" />
    <node id="j3" x="41.89" y="3.70" z="0.14" type="priority" />
    <node id="j10" x="35.18" y="5.06" type="priority" />
    <node id="j11" x="27.24" y="6.69" type="priority" />
    <node id="ring0" x="22.45" y="8.58" type="priority" />
    <node id="ring1" x="6.39" y="20.82" type="priority" />
    <node id="ring2" x="-3.05" y="19.15" type="priority" />
    <node id="ring3" x="-13.62" y="5.45" type="priority" />
    <node id="ring4" x="-12.63" y="-4.67" type="priority" />
    <node id="ring5" x="0.52" y="-16.11" type="priority" />
    <node id="ring6" x="11.20" y="-15.50" type="priority" />
    <node id="ring7" x="23.19" y="-1.70" type="priority" />
</nodes>
