<?xml version="1.0" encoding="UTF-8"?>
<!-- neuweiler: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<connections version="1.20">
    <connection from="e1r" to="e0r" fromLane="0" toLane="1" />
    <connection from="e6r" to="e5r" fromLane="0" toLane="1" />
    <connection from="e0" to="e2r" fromLane="0" toLane="0" />
    <connection from="e0" to="e1" fromLane="1" toLane="0" />
    <connection from="e0" to="e1" fromLane="2" toLane="1" />
    <connection from="e5" to="e7r" fromLane="0" toLane="0" />
    <connection from="e5" to="e6" fromLane="1" toLane="0" />
    <connection from="e5" to="e6" fromLane="2" toLane="1" />
    <connection from="e9r" to="e0r" fromLane="0" toLane="0" />
    <connection from="e4r" to="e5r" fromLane="0" toLane="0" />
</connections>
