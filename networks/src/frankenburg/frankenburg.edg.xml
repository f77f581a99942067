<?xml version="1.0" encoding="UTF-8"?>
<!-- frankenburg: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <edge id="e0r" from="j0" to="j1" priority="1" numLanes="1" speed="13.89" shape="39.00,-32.00 5.16,-40.94" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e1r" from="j2" to="j0" priority="1" numLanes="1" speed="13.89" shape="59.75,-66.50 49.22,-41.64 48.99,-41.08 48.81,-40.62 48.64,-40.15 48.48,-39.67 48.32,-39.20 48.18,-38.72 48.05,-38.24 47.92,-37.75 47.81,-37.27 47.70,-36.78 47.60,-36.29 47.52,-35.80 47.44,-35.30 47.37,-34.81" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j0" to="j3" priority="1" numLanes="1" speed="13.89" shape="57.50,-28.70 103.82,-20.75" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e3r" from="j4" to="j0" priority="1" numLanes="1" speed="13.89" shape="19.00,6.20 40.86,-14.35 41.29,-14.77 41.64,-15.12 41.98,-15.49 42.31,-15.86 42.63,-16.24 42.95,-16.63 43.25,-17.03 43.54,-17.44 43.83,-17.85 44.10,-18.27 44.36,-18.69 44.61,-19.13 44.85,-19.57 45.08,-20.01 45.30,-20.46 45.51,-20.91 45.70,-21.38 45.88,-21.84 46.06,-22.31 46.22,-22.78 46.37,-23.26 46.51,-23.74" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e0" from="j1" to="j0" priority="1" numLanes="1" speed="13.89" shape="5.16,-40.94 39.00,-32.00" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e1" from="j0" to="j2" priority="1" numLanes="1" speed="13.89" shape="47.37,-34.81 47.44,-35.30 47.52,-35.80 47.60,-36.29 47.70,-36.78 47.81,-37.27 47.92,-37.75 48.05,-38.24 48.18,-38.72 48.32,-39.20 48.48,-39.67 48.64,-40.15 48.81,-40.62 48.99,-41.08 49.22,-41.64 59.75,-66.50" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2" from="j3" to="j0" priority="1" numLanes="1" speed="13.89" shape="103.82,-20.75 57.50,-28.70" width="4.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e3" from="j0" to="j4" priority="1" numLanes="1" speed="13.89" shape="46.51,-23.74 46.37,-23.26 46.22,-22.78 46.06,-22.31 45.88,-21.84 45.70,-21.38 45.51,-20.91 45.30,-20.46 45.08,-20.01 44.85,-19.57 44.61,-19.13 44.36,-18.69 44.10,-18.27 43.83,-17.85 43.54,-17.44 43.25,-17.03 42.95,-16.63 42.63,-16.24 42.31,-15.86 41.98,-15.49 41.64,-15.12 41.29,-14.77 40.86,-14.35 19.00,6.20" width="3.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
</edges>
