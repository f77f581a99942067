<?xml version="1.0" encoding="UTF-8"?>
<!-- bendplatz: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-57.28,-156.35,163.95,89.88" origBoundary="-57.28,-156.35,163.95,89.88" projParameter="!" />
    <node id="j0" x="55.85" y="-32.79" type="priority" />
    <node id="j1" x="-51.95" y="89.88" type="priority" />
    <node id="j2" x="-57.28" y="-141.71" type="priority" />
    <node id="j3" x="163.95" y="-156.35" type="priority" />
    <node id="j4" x="161.20" y="87.93" type="priority" />
</nodes>
