<?xml version="1.0" encoding="UTF-8"?>
<!-- bendplatz: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="28.01,-66.87,83.99,0.40" origBoundary="28.01,-66.87,83.99,0.40" projParameter="!" />
    <node id="j0" x="55.85" y="-32.79" type="priority" />
    <node id="j1" x="28.01" y="0.40" type="priority" />
    <node id="j2" x="29.85" y="-59.19" type="priority" />
    <node id="j3" x="83.99" y="-66.87" type="priority" />
    <node id="j4" x="82.00" y="-2.22" type="priority" />
</nodes>
