<?xml version="1.0" encoding="UTF-8"?>
<!-- neuweiler: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="11.50,-92.43,148.66,1.90" origBoundary="11.50,-92.43,148.66,1.90" projParameter="!" />
    <node id="j0" x="61.69" y="-41.73" type="priority" />
    <node id="j1" x="11.50" y="-28.46" type="priority" />
    <node id="j2" x="73.53" y="-64.44" type="priority" />
    <node id="j3" x="26.00" y="-32.30" type="priority" />
    <node id="j4" x="101.21" y="-52.18" type="priority" />
    <node id="j5" x="57.22" y="-87.63" type="dead_end" />
    <node id="j6" x="88.80" y="-29.23" type="priority" />
    <node id="j7" x="62.29" y="-89.92" type="priority" />
    <node id="j8" x="68.41" y="-92.43" type="dead_end" />
    <node id="j9" x="148.66" y="-68.69" type="priority" />
    <node id="j10" x="133.65" y="-63.15" type="priority" />
    <node id="j11" x="107.69" y="-2.72" type="dead_end" />
    <node id="j12" x="102.41" y="-0.48" type="priority" />
    <node id="j13" x="96.90" y="1.90" type="dead_end" />
</nodes>
