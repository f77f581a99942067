<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb6: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-88.55,-228.17,220.92,123.42" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.79151402289521 +lon_0=11.37743667580125 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e1r" from="j11" to="j14" priority="1" numLanes="1" speed="13.89" shape="-88.55,67.56 -80.28,60.31 -79.52,59.66 -79.14,59.33 -78.38,58.69 -77.61,58.05 -77.22,57.73 -76.44,57.10 -75.66,56.48 -74.88,55.86 -74.08,55.25 -73.29,54.64 -72.49,54.05 -72.20,53.83" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j16" to="j5" priority="1" numLanes="1" speed="13.89" shape="-6.78,-28.92 -6.67,-28.49 -6.58,-28.05 -6.50,-27.62 -6.43,-27.18 -6.37,-26.74 -6.32,-26.30" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j12" to="ring7" priority="1" numLanes="1" speed="13.89" shape="20.25,-4.84 19.92,-4.48 19.60,-4.12 19.28,-3.75 18.98,-3.38 18.68,-3.00 18.40,-2.62 18.11,-2.24 17.82,-1.87 17.53,-1.50 17.22,-1.15 16.91,-0.80 16.60,-0.46 16.27,-0.14 15.92,0.17 15.57,0.47 15.19,0.76 14.81,1.03 14.40,1.28" width="3.94" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j10" to="ring1" priority="1" numLanes="1" speed="13.89" shape="-1.21,26.99 -1.39,26.53 -1.57,26.08 -1.77,25.63 -1.98,25.19 -2.21,24.76 -2.44,24.34 -2.70,23.92 -2.97,23.52 -3.25,23.12 -3.52,22.72 -3.78,22.32 -4.04,21.91 -4.28,21.50 -4.51,21.09 -4.73,20.66 -4.94,20.24 -5.14,19.80 -5.31,19.36 -5.48,18.91 -5.62,18.45" width="3.69" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e19r" from="j8" to="j15" priority="1" numLanes="1" speed="13.89" shape="220.92,-179.08 73.55,-53.43 72.40,-52.46 71.26,-51.50 70.49,-50.86 69.34,-49.90 68.56,-49.26 67.79,-48.63 67.02,-48.00 66.24,-47.36 65.07,-46.42 63.90,-45.48 63.12,-44.86 59.74,-42.18 58.96,-41.56 58.18,-40.94 57.01,-40.00 55.45,-38.74 54.68,-38.11 52.57,-36.39" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j0" to="j14" priority="1" numLanes="1" speed="13.89" shape="-31.56,21.41 -32.79,22.28 -33.60,22.86 -34.42,23.44 -35.23,24.02 -36.04,24.61 -36.85,25.20 -37.65,25.79 -38.86,26.68 -40.07,27.57 -40.87,28.17 -42.07,29.07 -42.87,29.67 -43.65,30.27" width="3.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j3" to="j16" priority="1" numLanes="2" speed="13.89" shape="-46.23,-228.17 -15.91,-65.93 -15.64,-64.46 -15.37,-62.98 -15.20,-62.00 -15.03,-61.01 -14.85,-60.03 -14.60,-58.55 -14.44,-57.56 -14.28,-56.57 -14.03,-55.09" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e22r" from="j7" to="j17" priority="1" numLanes="1" speed="13.89" shape="4.00,27.36 5.97,40.50 6.26,42.48 6.48,43.96 6.62,44.95 6.82,46.44 7.22,49.34" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j15" to="j12" priority="1" numLanes="1" speed="13.89" shape="31.28,-15.74 29.96,-14.46 28.40,-12.95 28.13,-12.68 27.76,-12.34 27.38,-12.02 26.99,-11.70 26.78,-11.54 26.37,-11.24 25.96,-10.95 25.55,-10.67 25.32,-10.52 23.86,-9.56 20.39,-7.30" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="j17" to="j10" priority="1" numLanes="1" speed="13.89" shape="5.25,49.68 4.87,47.92 4.66,46.95 4.36,45.48 3.95,43.52 3.76,42.54 3.56,41.56 3.27,40.09 0.91,27.97" width="3.64" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e30r" from="j2" to="j17" priority="1" numLanes="1" speed="13.89" shape="19.18,123.42 17.98,117.01 17.71,115.53 17.53,114.55 17.36,113.57 15.14,101.14 14.97,100.16 14.71,98.68 13.86,93.68" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e31r_0" from="j16" to="j15" priority="1" numLanes="1" speed="13.89" shape="-1.68,-33.55 -1.32,-33.21 -0.96,-32.87 -0.60,-32.54 -0.23,-32.20 0.14,-31.88 0.51,-31.55 0.88,-31.23 1.26,-30.92 1.64,-30.60 2.02,-30.30 2.41,-30.00 2.81,-29.71 3.21,-29.42 3.61,-29.15 4.02,-28.87 4.43,-28.61 4.85,-28.35 5.27,-28.10 5.70,-27.86 6.13,-27.63 6.57,-27.41 7.01,-27.19 7.45,-26.98 7.90,-26.78 8.35,-26.59 8.81,-26.40 9.26,-26.22 9.72,-26.04 10.18,-25.87 10.65,-25.71 11.11,-25.55 11.58,-25.40 12.05,-25.25 12.52,-25.12 12.99,-24.99 13.47,-24.87 13.95,-24.75 14.43,-24.65 14.91,-24.56 15.39,-24.47 15.87,-24.40 16.36,-24.33 16.85,-24.28 17.34,-24.23 17.83,-24.19 18.32,-24.16 18.81,-24.14 19.30,-24.12 19.79,-24.11 20.28,-24.10 20.78,-24.10 21.27,-24.10 21.76,-24.10 22.26,-24.11" width="5.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e36r" from="j13" to="j1" priority="1" numLanes="1" speed="13.89" shape="-32.04,17.40 -31.65,17.09 -31.24,16.79 -30.78,16.47 -30.37,16.20 -29.95,15.91 -29.54,15.63 -29.15,15.35 -28.74,15.06 -28.33,14.78 -27.92,14.50 -27.50,14.21 -27.09,13.94 -26.67,13.66 -26.25,13.38 -25.85,13.12" width="3.83" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e5r" from="j1" to="ring3" priority="1" numLanes="1" speed="13.89" shape="-25.78,10.62 -25.40,10.30 -25.03,9.98 -24.67,9.65 -24.31,9.32 -23.95,8.98 -23.60,8.64 -23.27,8.28 -22.94,7.92 -22.62,7.55 -22.29,7.20 -21.95,6.87 -21.59,6.55 -21.23,6.24 -20.87,5.95 -20.49,5.68 -20.10,5.42 -19.70,5.18 -19.29,4.95 -18.86,4.74" width="4.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e9r_1" from="j5" to="ring5" priority="1" numLanes="1" speed="13.89" shape="-3.65,-24.30 -3.48,-23.84 -3.31,-23.38 -3.13,-22.93 -2.94,-22.48 -2.75,-22.03 -2.56,-21.58 -2.36,-21.14 -2.15,-20.70 -1.94,-20.27 -1.71,-19.84 -1.48,-19.42 -1.24,-19.00 -1.02,-18.58 -0.82,-18.15 -0.63,-17.72 -0.47,-17.28 -0.32,-16.83 -0.19,-16.39 -0.07,-15.93 0.03,-15.48 0.10,-15.01 0.16,-14.54" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e1" from="j14" to="j11" priority="1" numLanes="1" speed="13.89" shape="-72.20,53.83 -72.49,54.05 -73.29,54.64 -74.08,55.25 -74.88,55.86 -75.66,56.48 -76.44,57.10 -77.22,57.73 -77.61,58.05 -78.38,58.69 -79.14,59.33 -79.52,59.66 -80.28,60.31 -88.55,67.56" width="4.86" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13_0" from="j6" to="j16" priority="1" numLanes="1" speed="13.89" shape="-8.48,-22.01 -8.62,-22.47 -8.76,-22.92 -8.89,-23.38 -9.01,-23.83 -9.13,-24.29 -9.24,-24.74 -9.34,-25.19 -9.44,-25.65 -9.53,-26.11 -9.61,-26.56 -9.69,-27.02 -9.77,-27.49 -9.85,-27.95 -9.92,-28.42 -10.00,-28.89 -10.08,-29.36 -10.16,-29.83" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13_1" from="ring4" to="j6" priority="1" numLanes="1" speed="13.89" shape="-11.18,-12.20 -11.26,-12.67 -11.32,-13.14 -11.37,-13.61 -11.39,-14.08 -11.39,-14.55 -11.38,-15.02 -11.33,-15.48 -11.25,-15.93 -11.14,-16.38 -11.01,-16.83 -10.84,-17.28 -10.65,-17.72 -10.45,-18.16" width="4.06" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e19" from="j15" to="j8" priority="1" numLanes="2" speed="13.89" shape="52.57,-36.39 54.68,-38.11 55.45,-38.74 57.01,-40.00 58.18,-40.94 58.96,-41.56 59.74,-42.18 63.12,-44.86 63.90,-45.48 65.07,-46.42 66.24,-47.36 67.02,-48.00 67.79,-48.63 68.56,-49.26 69.34,-49.90 70.49,-50.86 71.26,-51.50 72.40,-52.46 73.55,-53.43 220.92,-179.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.70" />
        <lane index="1" width="4.25" />
    </edge>
    <edge id="e20" from="ring0" to="j7" priority="1" numLanes="1" speed="13.89" shape="7.08,15.87 5.70,24.23 5.72,24.72 5.75,25.16 5.79,25.60 5.84,26.03 5.98,26.91" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e21" from="j16" to="j3" priority="1" numLanes="1" speed="13.89" shape="-14.03,-55.09 -14.28,-56.57 -14.44,-57.56 -14.60,-58.55 -14.85,-60.03 -15.03,-61.01 -15.20,-62.00 -15.37,-62.98 -15.64,-64.46 -15.91,-65.93 -46.23,-228.17" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e23" from="ring6" to="j9" priority="1" numLanes="1" speed="13.89" shape="8.73,-10.55 9.16,-10.76 9.59,-10.95 10.03,-11.11 10.48,-11.26 10.93,-11.38 11.38,-11.49 11.84,-11.59 12.30,-11.67 12.76,-11.74 13.24,-11.79 13.72,-11.81 14.20,-11.83 14.69,-11.84 15.18,-11.86 15.67,-11.89" width="5.02" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e27" from="j9" to="j15" priority="1" numLanes="1" speed="13.89" shape="18.38,-10.99 18.81,-11.24 19.31,-11.53 19.86,-11.65 20.29,-11.83 20.75,-12.02 21.20,-12.22 21.62,-12.44 22.01,-12.69 24.04,-14.11 24.44,-14.40 24.85,-14.69 25.26,-14.98 25.90,-15.45 26.30,-15.75" width="4.13" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e30" from="j17" to="j2" priority="1" numLanes="1" speed="13.89" shape="13.86,93.68 14.71,98.68 14.97,100.16 15.14,101.14 17.36,113.57 17.53,114.55 17.71,115.53 17.98,117.01 19.18,123.42" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e38" from="ring2" to="j4" priority="1" numLanes="1" speed="13.89" shape="-12.43,15.39 -12.86,15.58 -13.29,15.75 -13.72,15.90 -14.16,16.04 -14.60,16.15 -15.04,16.26 -15.49,16.35 -15.94,16.43 -16.39,16.50 -16.85,16.55 -17.31,16.60 -17.78,16.64 -18.24,16.68 -18.71,16.74 -19.17,16.82 -19.63,16.92 -20.09,17.03 -20.55,17.15 -21.01,17.28 -21.47,17.42" width="4.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e40" from="j14" to="j13" priority="1" numLanes="1" speed="13.89" shape="-44.95,28.75 -44.08,27.93 -43.35,27.24 -42.99,26.90 -42.25,26.22 -41.52,25.55 -40.78,24.88 -40.40,24.54 -39.66,23.88 -38.91,23.21 -38.53,22.88 -37.78,22.22 -37.40,21.90 -36.65,21.24 -36.27,20.92 -35.51,20.27 -35.12,19.95 -34.36,19.31 -33.59,18.67 -32.82,18.03 -32.04,17.40" width="3.74" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j4" to="j0" priority="1" numLanes="1" speed="13.89" shape="-24.01,16.24 -24.38,16.45 -24.81,16.70 -25.24,16.96 -25.66,17.22 -26.08,17.49 -26.50,17.77 -26.92,18.05 -27.33,18.33 -27.85,18.70 -28.26,18.99 -28.66,19.29 -29.07,19.58 -29.91,20.21 -30.31,20.51 -30.71,20.80 -31.12,21.09 -31.53,21.38" width="3.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="7.08,15.87 5.17,17.00 3.13,17.86 0.99,18.44 -1.21,18.73 -3.42,18.74 -5.62,18.45" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-5.62,18.45 -8.04,17.77 -10.32,16.75 -12.43,15.39" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="-11.76,14.49 -13.26,13.20 -14.58,11.73 -15.71,10.10 -16.63,8.34 -17.31,6.49 -17.76,4.56" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="-17.76,4.56 -17.96,2.52 -17.89,0.48 -17.55,-1.54 -16.96,-3.49 -16.11,-5.35 -15.03,-7.09 -13.74,-8.67 -12.24,-10.06 -10.58,-11.25" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-11.18,-12.20 -9.09,-13.31 -6.86,-14.10 -4.55,-14.58 -2.20,-14.73 0.16,-14.54" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="-0.01,-13.43 2.17,-12.94 4.26,-12.15 6.21,-11.06 7.99,-9.71" />
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="7.99,-9.71 9.46,-8.23 10.73,-6.56 11.76,-4.73 12.54,-2.79 13.05,-0.75 13.28,1.33" />
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="14.40,1.28 14.36,3.41 14.05,5.51 13.47,7.57 12.64,9.53 11.57,11.37 10.27,13.06 8.77,14.57 7.08,15.87" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
