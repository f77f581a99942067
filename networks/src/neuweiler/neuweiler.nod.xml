<?xml version="1.0" encoding="UTF-8"?>
<!-- neuweiler: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-104.50,-202.07,261.24,112.57" origBoundary="-104.50,-202.07,261.24,112.57" projParameter="!" />
    <node id="j0" x="61.69" y="-41.73" type="priority" />
    <node id="j1" x="-104.50" y="2.26" type="priority" />
    <node id="j2" x="73.53" y="-64.44" type="priority" />
    <node id="j3" x="26.00" y="-32.30" type="priority" />
    <node id="j4" x="101.21" y="-52.18" type="priority" />
    <node id="j5" x="8.45" y="-197.27" type="dead_end" />
    <node id="j6" x="88.80" y="-29.23" type="priority" />
    <node id="j7" x="13.52" y="-199.56" type="priority" />
    <node id="j8" x="19.64" y="-202.07" type="dead_end" />
    <node id="j9" x="261.24" y="-110.24" type="priority" />
    <node id="j10" x="133.65" y="-63.15" type="priority" />
    <node id="j11" x="154.08" y="107.95" type="dead_end" />
    <node id="j12" x="148.80" y="110.19" type="priority" />
    <node id="j13" x="143.29" y="112.57" type="dead_end" />
</nodes>
