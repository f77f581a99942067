<?xml version="1.0" encoding="UTF-8"?>
<!-- neuweiler: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<connections version="1.20">
    <connection from="e0" to="e2r" fromLane="0" toLane="0" speed="4.68" />
    <connection from="e0" to="e1" fromLane="1" toLane="0" speed="4.92" />
    <connection from="e0" to="e1" fromLane="2" toLane="1" speed="12.60" />
    <connection from="e1" to="e13r" fromLane="0" toLane="0" speed="5.70" />
    <connection from="e1" to="e13r" fromLane="1" toLane="1" speed="6.57" />
    <connection from="e13r" to="e3r" fromLane="0" toLane="0" speed="4.32" />
    <connection from="e13r" to="e17r" fromLane="0" toLane="0" speed="7.12" />
    <connection from="e13r" to="e17r" fromLane="1" toLane="1" speed="6.57" />
    <connection from="e17r" to="e6r" fromLane="0" toLane="0" speed="4.97" />
    <connection from="e17r" to="e21r" fromLane="0" toLane="0" speed="7.18" />
    <connection from="e17r" to="e21r" fromLane="1" toLane="1" speed="6.60" />
    <connection from="e1r" to="e0r" fromLane="0" toLane="1" speed="3.45" />
    <connection from="e21r" to="e8r" fromLane="0" toLane="0" speed="5.18" />
    <connection from="e21r" to="e25r" fromLane="0" toLane="0" speed="7.34" />
    <connection from="e21r" to="e25r" fromLane="1" toLane="1" speed="6.60" />
    <connection from="e25r" to="e1r" fromLane="0" toLane="0" speed="5.04" />
    <connection from="e25r" to="e13r" fromLane="0" toLane="0" speed="7.34" />
    <connection from="e25r" to="e13r" fromLane="1" toLane="1" speed="6.83" />
    <connection from="e3" to="e17r" fromLane="0" toLane="0" speed="4.78" />
    <connection from="e3" to="e17r" fromLane="1" toLane="1" speed="6.01" />
    <connection from="e4r" to="e5r" fromLane="0" toLane="0" speed="9.38" />
    <connection from="e5" to="e7r" fromLane="0" toLane="0" speed="6.96" />
    <connection from="e5" to="e6" fromLane="1" toLane="0" />
    <connection from="e5" to="e6" fromLane="2" toLane="1" />
    <connection from="e6" to="e21r" fromLane="0" toLane="0" speed="5.67" />
    <connection from="e6" to="e21r" fromLane="1" toLane="1" speed="5.78" />
    <connection from="e6r" to="e5r" fromLane="0" toLane="1" speed="4.41" />
    <connection from="e8" to="e25r" fromLane="0" toLane="0" speed="5.07" />
    <connection from="e8" to="e25r" fromLane="1" toLane="1" speed="6.02" />
    <connection from="e9r" to="e0r" fromLane="0" toLane="0" speed="4.17" />
</connections>
