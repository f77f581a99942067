<?xml version="1.0" encoding="UTF-8"?>
<!-- heckstrasse: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-102.20,-147.28,201.10,82.53" origBoundary="-102.20,-147.28,201.10,82.53" projParameter="!" />
    <node id="j0" x="186.93" y="28.09" type="priority" />
    <node id="j1" x="-102.20" y="82.53" type="priority" />
    <node id="j2" x="201.10" y="-144.87" type="priority" />
    <node id="j3" x="54.19" y="-24.25" type="priority" />
</nodes>
