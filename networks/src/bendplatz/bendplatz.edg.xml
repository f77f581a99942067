<?xml version="1.0" encoding="UTF-8"?>
<!-- bendplatz: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <edge id="e0r" from="j0" to="j1" priority="3" numLanes="1" speed="13.89" shape="48.00,-21.97 28.01,0.40 -51.95,89.88" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e1r" from="j0" to="j2" priority="1" numLanes="1" speed="13.89" shape="48.00,-42.00 29.85,-59.19 -57.28,-141.71" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e2r" from="j0" to="j3" priority="3" numLanes="1" speed="13.89" shape="64.00,-44.50 83.99,-66.87 163.95,-156.35" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e3r" from="j0" to="j4" priority="1" numLanes="1" speed="13.89" shape="65.50,-21.00 82.00,-2.22 161.20,87.93" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e0" from="j1" to="j0" priority="3" numLanes="2" speed="13.89" shape="-51.95,89.88 28.01,0.40 48.00,-21.97" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e1" from="j2" to="j0" priority="1" numLanes="1" speed="13.89" shape="-57.28,-141.71 29.85,-59.19 48.00,-42.00" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e2" from="j3" to="j0" priority="3" numLanes="2" speed="13.89" shape="163.95,-156.35 83.99,-66.87 64.00,-44.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.50" />
        <lane index="1" width="2.50" />
    </edge>
    <edge id="e3" from="j4" to="j0" priority="1" numLanes="1" speed="13.89" shape="161.20,87.93 82.00,-2.22 65.50,-21.00" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
</edges>
