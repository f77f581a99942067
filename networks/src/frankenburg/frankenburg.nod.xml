<?xml version="1.0" encoding="UTF-8"?>
<!-- frankenburg: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-110.86,-177.00,222.09,88.39" origBoundary="-110.86,-177.00,222.09,88.39" projParameter="!" />
    <node id="j0" x="48.23" y="-29.17" type="right_before_left" />
    <node id="j1" x="-110.86" y="-71.59" type="priority" />
    <node id="j2" x="106.55" y="-177.00" type="priority" />
    <node id="j3" x="222.09" y="-0.45" type="priority" />
    <node id="j4" x="-68.43" y="88.39" type="priority" />
</nodes>
