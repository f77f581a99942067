<?xml version="1.0" encoding="UTF-8"?>
<!-- frankenburg: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="5.16,-66.50,103.82,6.20" origBoundary="5.16,-66.50,103.82,6.20" projParameter="!" />
    <node id="j0" x="48.23" y="-29.17" type="right_before_left" />
    <node id="j1" x="5.16" y="-40.94" type="priority" />
    <node id="j2" x="59.75" y="-66.50" type="priority" />
    <node id="j3" x="103.82" y="-20.75" type="priority" />
    <node id="j4" x="19.00" y="6.20" type="priority" />
</nodes>
