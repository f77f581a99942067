<?xml version="1.0" encoding="UTF-8"?>
<!-- heckstrasse: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-6.06,-75.37,105.03,10.72" origBoundary="-6.06,-72.96,105.03,10.72" projParameter="!" />
    <node id="j0" x="73.88" y="-12.15" type="priority" />
    <node id="j1" x="-6.06" y="10.72" type="priority" />
    <node id="j2" x="105.03" y="-72.96" type="priority" />
    <node id="j3" x="54.19" y="-24.25" type="priority" />
</nodes>
