<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb6: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-88.55,-228.17,220.92,123.42" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.79151402289521 +lon_0=11.37743667580125 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e1r" from="j19" to="j23" priority="1" numLanes="1" speed="13.89" shape="-88.55,67.56 -80.28,60.31 -79.52,59.66 -79.14,59.33 -78.38,58.69 -77.61,58.05 -77.22,57.73 -76.44,57.10 -75.66,56.48 -74.88,55.86 -74.08,55.25 -73.29,54.64 -72.49,54.05 -72.20,53.83" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j25" to="j8" priority="1" numLanes="1" speed="13.89" shape="-6.78,-28.92 -6.56,-28.15 -6.43,-27.66 -6.29,-27.18 -6.11,-26.49" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j20" to="ring7" priority="1" numLanes="1" speed="13.89" shape="20.25,-4.84 20.14,-4.77 19.87,-4.44 19.53,-4.14 19.25,-3.86 18.97,-3.56 18.70,-3.26 18.45,-2.94 18.21,-2.62 17.98,-2.28 17.80,-1.98 17.58,-1.60 17.37,-1.22 17.18,-0.83 16.99,-0.43 16.81,-0.03 16.65,0.37 16.50,0.78 14.40,1.28" width="3.94" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j15" to="ring1" priority="1" numLanes="1" speed="13.89" shape="-1.21,26.99 -1.26,26.80 -1.38,26.38 -1.53,25.94 -1.73,25.69 -1.92,25.26 -2.12,24.86 -2.33,24.47 -2.54,24.08 -2.77,23.70 -3.01,23.33 -3.27,22.96 -3.40,22.77 -3.66,22.43 -3.92,22.13 -4.18,21.84 -4.46,21.56 -4.75,21.29 -5.05,21.04 -5.36,20.80 -5.67,20.57 -5.62,18.45" width="3.69" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e19r" from="j11" to="j24" priority="1" numLanes="1" speed="13.89" shape="220.92,-179.08 73.55,-53.43 72.40,-52.46 71.26,-51.50 70.49,-50.86 69.34,-49.90 68.56,-49.26 67.79,-48.63 67.02,-48.00 66.24,-47.36 65.07,-46.42 63.90,-45.48 63.12,-44.86 59.74,-42.18 58.96,-41.56 58.18,-40.94 57.01,-40.00 55.45,-38.74 54.68,-38.11 52.57,-36.39" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j0" to="j23" priority="1" numLanes="1" speed="13.89" shape="-31.56,21.41 -32.79,22.28 -33.60,22.86 -34.42,23.44 -35.23,24.02 -36.04,24.61 -36.85,25.20 -37.65,25.79 -38.86,26.68 -40.07,27.57 -40.87,28.17 -42.07,29.07 -42.87,29.67 -43.65,30.27" width="3.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j4" to="j25" priority="1" numLanes="2" speed="13.89" shape="-46.23,-228.17 -15.91,-65.93 -15.64,-64.46 -15.37,-62.98 -15.20,-62.00 -15.03,-61.01 -14.85,-60.03 -14.60,-58.55 -14.44,-57.56 -14.28,-56.57 -14.03,-55.09" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e22r" from="j10" to="j26" priority="1" numLanes="1" speed="13.89" shape="4.00,27.36 5.97,40.50 6.26,42.48 6.48,43.96 6.62,44.95 6.82,46.44 7.22,49.34" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j12" to="j21" priority="1" numLanes="1" speed="13.89" shape="28.40,-12.95 28.13,-12.68 27.76,-12.34 27.38,-12.02 26.99,-11.70 26.78,-11.54 26.37,-11.24 25.96,-10.95 25.55,-10.67 25.32,-10.52 23.86,-9.56" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j24" to="j12" priority="1" numLanes="1" speed="13.89" shape="31.28,-15.74 29.96,-14.46 28.40,-12.95" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="j26" to="j15" priority="1" numLanes="1" speed="13.89" shape="5.25,49.68 4.87,47.92 4.66,46.95 4.36,45.48 3.95,43.52 3.76,42.54 3.56,41.56 3.27,40.09 0.91,27.97" width="3.64" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e30r" from="j3" to="j26" priority="1" numLanes="1" speed="13.89" shape="19.18,123.42 17.98,117.01 17.71,115.53 17.53,114.55 17.36,113.57 15.14,101.14 14.97,100.16 14.71,98.68 13.86,93.68" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e31r_0" from="j25" to="j16" priority="1" numLanes="1" speed="13.89" shape="-1.68,-33.55 -1.59,-33.46" width="5.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e31r_1" from="j16" to="j24" priority="1" numLanes="1" speed="13.89" shape="-0.98,-33.38 -0.77,-32.67 -0.60,-32.51 -0.23,-32.18 0.23,-31.76 0.61,-31.43 0.98,-31.11 1.37,-30.78 1.75,-30.47 2.15,-30.16 2.54,-29.85 2.69,-29.73 3.09,-29.44 3.50,-29.15 3.91,-28.87 4.34,-28.60 4.76,-28.34 5.20,-28.09 5.66,-27.84 6.10,-27.60 6.54,-27.37 6.99,-27.15 7.45,-26.94 7.90,-26.73 8.36,-26.54 8.83,-26.35 9.18,-26.22 9.48,-26.10 9.95,-25.93 10.42,-25.76 10.89,-25.60 11.37,-25.44 11.85,-25.29 12.32,-25.14 12.80,-25.00 13.28,-24.86 13.80,-24.73 14.29,-24.61 14.78,-24.51 15.27,-24.42 15.76,-24.35 16.26,-24.28 16.75,-24.23 17.25,-24.20 17.84,-24.16 18.34,-24.13 18.84,-24.11 19.34,-24.09 19.84,-24.08 20.34,-24.08 20.84,-24.08 21.34,-24.08 21.62,-24.09 22.12,-24.11 22.26,-24.11" width="5.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e35r" from="j18" to="j2" priority="1" numLanes="1" speed="13.89" shape="-29.15,15.35 -28.74,15.06 -28.33,14.78 -27.92,14.50 -27.50,14.21 -27.09,13.94 -26.67,13.66 -26.25,13.38 -25.85,13.12" width="3.83" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e36r" from="j22" to="j18" priority="1" numLanes="1" speed="13.89" shape="-32.04,17.40 -31.65,17.09 -31.24,16.79 -30.78,16.47 -30.37,16.20 -29.95,15.91 -29.54,15.63 -29.15,15.35" width="3.74" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e39r" from="j21" to="j20" priority="1" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e5r" from="j2" to="ring3" priority="1" numLanes="1" speed="13.89" shape="-25.78,10.62 -25.45,10.38 -25.08,10.12 -24.72,9.84 -24.42,9.38 -24.06,9.06 -23.72,8.74 -23.38,8.43 -23.06,8.10 -22.73,7.78 -22.41,7.44 -22.28,7.31 -22.00,7.00 -21.76,6.70 -21.53,6.39 -21.32,6.07 -21.12,5.74 -20.94,5.40 -18.86,4.74" width="4.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e9r_0" from="j8" to="j7" priority="1" numLanes="1" speed="13.89" shape="-6.11,-26.49 -6.32,-26.30" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9r_1" from="j7" to="ring5" priority="1" numLanes="1" speed="13.89" shape="-3.65,-24.30 -3.60,-24.15 -3.45,-23.70 -3.29,-23.25 -3.13,-22.80 -2.96,-22.34 -2.79,-21.87 -2.62,-21.44 -2.44,-20.99 -2.14,-20.65 -1.93,-20.21 -1.72,-19.78 -1.51,-19.35 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.16,-14.54" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e1" from="j23" to="j19" priority="1" numLanes="1" speed="13.89" shape="-72.20,53.83 -72.49,54.05 -73.29,54.64 -74.08,55.25 -74.88,55.86 -75.66,56.48 -76.44,57.10 -77.22,57.73 -77.61,58.05 -78.38,58.69 -79.14,59.33 -79.52,59.66 -80.28,60.31 -88.55,67.56" width="4.86" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13_0" from="j9" to="j17" priority="1" numLanes="1" speed="13.89" shape="-8.48,-22.01 -8.84,-22.19" width="4.02" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13_1" from="ring4" to="j9" priority="1" numLanes="1" speed="13.89" shape="-11.18,-12.20 -11.95,-14.11 -11.77,-14.48 -11.61,-14.85 -11.46,-15.24 -11.32,-15.62 -11.20,-16.02 -11.11,-16.33 -11.01,-16.73 -10.92,-17.13 -10.84,-17.54 -10.77,-17.94 -10.72,-18.35 -10.45,-18.16" width="4.06" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e19" from="j24" to="j11" priority="1" numLanes="2" speed="13.89" shape="52.57,-36.39 54.68,-38.11 55.45,-38.74 57.01,-40.00 58.18,-40.94 58.96,-41.56 59.74,-42.18 63.12,-44.86 63.90,-45.48 65.07,-46.42 66.24,-47.36 67.02,-48.00 67.79,-48.63 68.56,-49.26 69.34,-49.90 70.49,-50.86 71.26,-51.50 72.40,-52.46 73.55,-53.43 220.92,-179.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.70" />
        <lane index="1" width="4.25" />
    </edge>
    <edge id="e20" from="ring0" to="j10" priority="1" numLanes="1" speed="13.89" shape="7.08,15.87 5.70,24.23 5.72,24.72 5.75,25.16 5.79,25.60 5.84,26.03 5.98,26.91" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e21" from="j25" to="j4" priority="1" numLanes="1" speed="13.89" shape="-14.03,-55.09 -14.28,-56.57 -14.44,-57.56 -14.60,-58.55 -14.85,-60.03 -15.03,-61.01 -15.20,-62.00 -15.37,-62.98 -15.64,-64.46 -15.91,-65.93 -46.23,-228.17" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e23" from="ring6" to="j13" priority="1" numLanes="1" speed="13.89" shape="4.40,-13.31 5.99,-16.64 8.49,-15.29 8.87,-15.19 9.24,-15.10 9.62,-15.02 9.99,-14.95 10.37,-14.89 10.75,-14.84 11.12,-14.80 11.50,-14.77 11.87,-14.75 12.25,-14.73 12.62,-14.72 12.94,-14.72 13.22,-14.74 13.40,-14.76 13.58,-14.79 13.77,-14.82 13.95,-14.86 14.13,-14.89 14.32,-14.93 14.58,-14.99 14.66,-15.01 15.51,-11.82 15.67,-11.89" width="5.02" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e27" from="j13" to="j14" priority="1" numLanes="1" speed="13.89" shape="18.38,-10.99 18.81,-11.24 19.31,-11.53 19.86,-11.65 20.29,-11.83 20.75,-12.02 21.20,-12.22 21.62,-12.44 22.03,-12.70" width="4.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28" from="j14" to="j24" priority="1" numLanes="1" speed="13.89" shape="22.01,-12.69 24.04,-14.11 24.44,-14.40 24.85,-14.69 25.26,-14.98 25.90,-15.45 26.30,-15.75" width="4.13" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e3" from="j5" to="j0" priority="1" numLanes="1" speed="13.89" shape="-27.33,18.33 -27.85,18.70 -28.26,18.99 -28.66,19.29 -29.07,19.58 -29.91,20.21 -30.31,20.51 -30.71,20.80 -31.12,21.09 -31.53,21.38" width="3.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e30" from="j26" to="j3" priority="1" numLanes="1" speed="13.89" shape="13.86,93.68 14.71,98.68 14.97,100.16 15.14,101.14 17.36,113.57 17.53,114.55 17.71,115.53 17.98,117.01 19.18,123.42" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e34" from="j17" to="j1" priority="1" numLanes="1" speed="13.89" shape="-8.84,-22.19 -9.13,-23.84 -9.60,-26.54 -9.78,-27.60" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e38" from="ring2" to="j6" priority="1" numLanes="1" speed="13.89" shape="-12.43,15.39 -13.91,16.81 -14.23,16.72 -14.56,16.64 -14.89,16.57 -15.22,16.52 -15.55,16.48 -15.88,16.46 -16.21,16.45 -16.55,16.45 -16.88,16.47 -17.24,16.51 -17.49,16.55 -17.78,16.60 -18.23,16.69 -18.67,16.78 -19.10,16.87 -19.54,16.97 -19.98,17.09 -20.21,17.15 -20.36,16.95 -20.87,17.16 -21.30,17.34 -21.47,17.42" width="4.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e4" from="j1" to="j25" priority="1" numLanes="1" speed="13.89" shape="-9.78,-27.60 -9.91,-28.35 -10.16,-29.83" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e40" from="j23" to="j22" priority="1" numLanes="1" speed="13.89" shape="-44.95,28.75 -44.08,27.93 -43.35,27.24 -42.99,26.90 -42.25,26.22 -41.52,25.55 -40.78,24.88 -40.40,24.54 -39.66,23.88 -38.91,23.21 -38.53,22.88 -37.78,22.22 -37.40,21.90 -36.65,21.24 -36.27,20.92 -35.51,20.27 -35.12,19.95 -34.36,19.31 -33.59,18.67 -32.82,18.03 -32.04,17.40" width="3.74" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j6" to="j5" priority="1" numLanes="1" speed="13.89" shape="-24.01,16.24 -24.38,16.45 -24.81,16.70 -25.24,16.96 -25.66,17.22 -26.08,17.49 -26.50,17.77 -26.92,18.05 -27.33,18.33" width="4.09" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="7.08,15.87 5.17,17.00 3.13,17.86 0.99,18.44 -1.21,18.73 -3.42,18.74 -5.62,18.45" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-5.62,18.45 -8.04,17.77 -10.32,16.75 -12.43,15.39" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="-11.76,14.49 -13.26,13.20 -14.58,11.73 -15.71,10.10 -16.63,8.34 -17.31,6.49 -17.76,4.56" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="-17.76,4.56 -17.96,2.52 -17.89,0.48 -17.55,-1.54 -16.96,-3.49 -16.11,-5.35 -15.03,-7.09 -13.74,-8.67 -12.24,-10.06 -10.58,-11.25" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-11.18,-12.20 -9.09,-13.31 -6.86,-14.10 -4.55,-14.58 -2.20,-14.73 0.16,-14.54" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="0.16,-14.54 2.32,-14.07 4.40,-13.31" />
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="2" speed="8.33" width="2.24" spreadType="center" shape="3.95,-12.29 5.66,-11.40 7.26,-10.31 8.71,-9.04 9.99,-7.59 11.08,-6.00 11.96,-4.28 12.63,-2.47 13.07,-0.59 13.28,1.33" />
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="14.40,1.28 14.36,3.41 14.05,5.51 13.47,7.57 12.64,9.53 11.57,11.37 10.27,13.06 8.77,14.57 7.08,15.87" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
