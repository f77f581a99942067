<?xml version="1.0" encoding="UTF-8"?>
<!-- heckstrasse: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <edge id="e0r" from="j3" to="j0" priority="1" numLanes="1" speed="13.89" shape="59.75,-17.18 73.88,-12.15" width="3.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e1r" from="j3" to="j1" priority="3" numLanes="1" speed="13.89" shape="34.00,-19.20 -6.06,10.72" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="35.20,-17.60 -4.86,12.32" width="3.75" />
    </edge>
    <edge id="e2r" from="j3" to="j2" priority="3" numLanes="1" speed="13.89" shape="63.20,-45.40 103.23,-75.37" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="62.00,-47.00 102.03,-76.97" width="3.75" />
    </edge>
    <edge id="e0" from="j0" to="j3" priority="1" numLanes="1" speed="13.89" shape="73.88,-12.15 59.75,-17.18 59.18,-17.38 58.24,-17.71 57.30,-18.04 56.82,-18.20 55.87,-18.52 54.93,-18.83 53.97,-19.14 53.02,-19.45 52.12,-19.73 51.11,-20.04 50.16,-20.33 49.20,-20.62 48.24,-20.90 47.28,-21.18 46.32,-21.45 44.39,-22.00" width="3.10" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e1" from="j1" to="j3" priority="3" numLanes="2" speed="13.89" shape="-6.06,10.72 34.00,-19.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.75" shape="-9.05,6.71 31.01,-23.21" />
        <lane index="1" width="3.00" shape="-7.03,9.42 33.03,-20.50" />
    </edge>
    <edge id="e2" from="j2" to="j3" priority="3" numLanes="1" speed="13.89" shape="105.03,-72.96 65.00,-43.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="106.23,-71.36 66.20,-41.40" width="3.75" />
    </edge>
</edges>
