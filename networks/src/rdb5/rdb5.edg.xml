<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb5: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-91.57,-95.76,87.70,66.31" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.39882446149754 +lon_0=10.72527927814298 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e10r" from="j15" to="j7" priority="1" numLanes="1" speed="13.89" shape="-23.32,-17.67,0.07 -20.36,-16.59,0.07" width="3.51" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13r" from="ring2" to="j4" priority="1" numLanes="1" speed="13.89" shape="-0.74,-14.62 -0.93,-15.07 -1.08,-15.53 -1.21,-15.98 -1.31,-16.44 -1.39,-16.89 -1.43,-17.35 -1.45,-17.80 -1.41,-18.24 -1.33,-18.66 -1.20,-19.06 -1.02,-19.45 -0.80,-19.82 -0.52,-20.18 -0.21,-20.52 0.11,-20.84 0.46,-21.16 0.82,-21.46 1.20,-21.75 1.60,-22.02 2.01,-22.29 2.42,-22.56 2.82,-22.85 3.21,-23.14 3.60,-23.44 3.97,-23.75 4.34,-24.07 4.71,-24.40 5.06,-24.74 5.40,-25.09 5.73,-25.45 6.05,-25.82 6.35,-26.20 6.64,-26.59 6.92,-26.99 7.19,-27.39 7.45,-27.81 7.69,-28.23 7.93,-28.66 8.16,-29.10" width="4.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e15r" from="j14" to="j3" priority="1" numLanes="1" speed="13.89" shape="16.54,-37.12 14.96,-33.04 13.75,-29.90 13.57,-29.44 13.39,-28.97 13.15,-28.38" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j10" to="j14" priority="1" numLanes="1" speed="13.89" shape="41.48,-95.76 41.24,-95.31 40.78,-94.43 40.54,-93.99 40.08,-93.10 39.63,-92.21 39.18,-91.32 38.96,-90.87 38.52,-89.97 38.09,-89.07 37.74,-88.34 37.32,-87.44 36.90,-86.53 36.48,-85.62 36.28,-85.16 35.88,-84.25 35.48,-83.33 35.28,-82.87 34.89,-81.95 34.02,-79.88" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j11" to="j15" priority="1" numLanes="1" speed="13.89" shape="-91.57,-43.18,0.07 -69.81,-34.97,0.07" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j12" to="j8" priority="1" numLanes="1" speed="13.89" shape="29.99,8.78,0.10 27.52,7.81,0.10 27.05,7.62,0.10 26.59,7.43,0.10 26.13,7.23,0.10 25.67,7.03,0.10 25.22,6.82,0.10 24.77,6.61,0.10 24.61,6.53,0.10" width="3.52" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j7" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-18.43,-17.77 -17.95,-17.66 -17.47,-17.56 -16.99,-17.47 -16.51,-17.39 -16.03,-17.32 -15.54,-17.26 -15.06,-17.21 -14.57,-17.17 -14.08,-17.15 -13.60,-17.14 -13.11,-17.15 -12.62,-17.16 -12.13,-17.18 -11.64,-17.21 -11.15,-17.25 -10.67,-17.30 -10.18,-17.37 -9.70,-17.42 -9.22,-17.46 -8.75,-17.48 -8.28,-17.48 -7.82,-17.45 -7.36,-17.41 -6.90,-17.35 -6.45,-17.26 -6.00,-17.14 -5.56,-17.00 -5.12,-16.84 -4.68,-16.65 -4.24,-16.43 -3.80,-16.20 -3.37,-15.98 -2.93,-15.75 -2.49,-15.53 -2.06,-15.30 -1.62,-15.07 -1.18,-14.85 -0.74,-14.62" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e24r" from="j8" to="ring0" priority="1" numLanes="1" speed="13.89" shape="22.52,7.49 22.06,7.32 21.60,7.17 21.13,7.02 20.67,6.88 20.20,6.74 19.72,6.62 19.25,6.51 18.77,6.41 18.29,6.33 17.81,6.25 17.33,6.19 16.84,6.15 16.35,6.12 15.86,6.09 15.38,6.07 14.89,6.07 14.40,6.07 13.92,6.06 13.44,6.03 12.97,5.99 12.50,5.94 12.04,5.87 11.58,5.77 11.13,5.66 10.69,5.53 10.24,5.38 9.81,5.20 9.38,4.99 8.95,4.76 8.52,4.51 8.10,4.27 7.67,4.02 7.25,3.77 6.82,3.52 6.39,3.27 5.97,3.02 5.54,2.77" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j9" to="j12" priority="1" numLanes="1" speed="13.89" shape="87.70,34.69,0.10 86.31,34.11,0.10 84.93,33.52,0.10 83.55,32.93,0.10 82.18,32.33,0.10 81.26,31.93,0.10 80.35,31.52,0.10 79.43,31.12,0.10 77.97,30.46,0.10 77.06,30.05,0.10 76.15,29.63,0.10 74.79,29.00,0.10 73.89,28.58,0.10 72.98,28.15,0.10 72.08,27.72,0.10 71.17,27.29,0.10 70.27,26.86,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j13" to="j0" priority="1" numLanes="1" speed="13.89" shape="-10.04,22.37 -9.05,19.66 -8.87,19.19 -8.69,18.73 -8.51,18.26 -8.33,17.80 -8.07,17.16" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="ring0" to="j1" priority="1" numLanes="1" speed="13.89" shape="5.54,2.77 5.72,3.23 5.88,3.68 6.00,4.14 6.10,4.60 6.17,5.05 6.21,5.51 6.23,5.97 6.19,6.41 6.11,6.83 5.98,7.24 5.80,7.63 5.58,8.01 5.31,8.37 5.00,8.72 4.68,9.06 4.34,9.38 3.98,9.69 3.61,9.99 3.22,10.28 2.81,10.56 2.42,10.85 2.03,11.15 1.64,11.45 1.27,11.77 0.90,12.10 0.55,12.43 0.20,12.78 -0.14,13.13 -0.47,13.50 -0.79,13.87 -1.09,14.25 -1.38,14.64 -1.66,15.04 -1.93,15.45 -2.19,15.87 -2.44,16.29 -2.68,16.72 -2.91,17.16 -3.13,17.60" width="4.79" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j0" to="ring1" priority="1" numLanes="1" speed="13.89" shape="-9.42,15.14 -9.29,14.66 -9.17,14.18 -9.06,13.70 -8.96,13.22 -8.87,12.73 -8.80,12.24 -8.74,11.75 -8.70,11.26 -8.67,10.77 -8.66,10.27 -8.66,9.78 -8.68,9.28 -8.70,8.78 -8.74,8.29 -8.78,7.79 -8.84,7.30 -8.92,6.81 -8.98,6.32 -9.03,5.84 -9.06,5.36 -9.07,4.88 -9.06,4.41 -9.03,3.94 -8.98,3.48 -8.90,3.02 -8.79,2.56 -8.66,2.11 -8.51,1.66 -8.32,1.21 -8.11,0.76 -7.88,0.32 -7.66,-0.13 -7.43,-0.57 -7.21,-1.02 -6.98,-1.46 -6.76,-1.91 -6.53,-2.35 -6.31,-2.80" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e7r" from="j2" to="j13" priority="1" numLanes="1" speed="13.89" shape="-25.94,66.31 -25.35,64.72 -24.65,62.85 -24.29,61.92 -23.76,60.51 -23.26,59.23 -22.72,57.83 -22.17,56.43 -21.81,55.50" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j3" to="ring3" priority="1" numLanes="1" speed="13.89" shape="14.53,-26.32 14.40,-25.85 14.28,-25.37 14.17,-24.90 14.07,-24.42 13.98,-23.94 13.90,-23.46 13.84,-22.97 13.79,-22.49 13.76,-22.00 13.74,-21.51 13.74,-21.02 13.75,-20.53 13.77,-20.04 13.80,-19.55 13.84,-19.06 13.89,-18.58 13.94,-18.09 13.97,-17.61 13.98,-17.13 13.97,-16.66 13.94,-16.20 13.90,-15.73 13.83,-15.27 13.74,-14.82 13.62,-14.37 13.48,-13.92 13.32,-13.47 13.13,-13.03 12.91,-12.59 12.68,-12.16 12.45,-11.72 12.23,-11.28 12.00,-10.84 11.77,-10.40 11.55,-9.96 11.32,-9.52 11.09,-9.08" width="4.06" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e1" from="ring3" to="j5" priority="1" numLanes="1" speed="13.89" shape="11.09,-9.08 11.58,-9.06 12.08,-9.03 12.57,-8.99 13.05,-8.93 13.53,-8.87 14.01,-8.79 14.49,-8.70 14.96,-8.59 15.40,-8.45 15.83,-8.28 16.23,-8.07 16.62,-7.84 16.98,-7.57 17.32,-7.27 17.65,-6.95 17.96,-6.60 18.26,-6.24 18.54,-5.87 18.81,-5.47 19.06,-5.06 19.31,-4.63 19.57,-4.21 19.83,-3.80 20.10,-3.39 20.38,-2.99 20.66,-2.59 20.93,-2.18 21.20,-1.78 21.49,-1.40 21.80,-1.02 22.11,-0.66 22.44,-0.31 22.77,0.03 23.12,0.36 23.47,0.67 23.84,0.97 24.22,1.26 24.60,1.54 25.00,1.81 25.43,2.05 25.86,2.29 26.30,2.52" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e11" from="ring1" to="j6" priority="1" numLanes="1" speed="13.89" shape="-6.31,-2.80 -6.80,-2.72 -7.28,-2.66 -7.76,-2.62 -8.24,-2.60 -8.71,-2.60 -9.19,-2.61 -9.66,-2.65 -10.11,-2.72 -10.55,-2.83 -10.97,-2.98 -11.37,-3.17 -11.75,-3.39 -12.12,-3.66 -12.47,-3.95 -12.81,-4.27 -13.14,-4.60 -13.45,-4.95 -13.76,-5.31 -14.05,-5.69 -14.34,-6.08 -14.63,-6.47 -14.94,-6.85 -15.25,-7.23 -15.57,-7.59 -15.90,-7.95 -16.24,-8.31 -16.57,-8.66 -16.91,-9.01 -17.26,-9.35 -17.62,-9.67 -17.98,-9.99 -18.36,-10.30 -18.74,-10.60 -19.12,-10.90 -19.52,-11.18 -19.91,-11.46 -20.32,-11.73 -20.73,-11.99" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e14" from="j4" to="j14" priority="1" numLanes="1" speed="13.89" shape="10.75,-29.57 11.16,-30.48 11.37,-30.94 11.79,-31.84 14.70,-37.91" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16" from="j14" to="j10" priority="1" numLanes="1" speed="13.89" shape="34.02,-79.88 34.89,-81.95 35.28,-82.87 35.48,-83.33 35.88,-84.25 36.28,-85.16 36.48,-85.62 36.90,-86.53 37.32,-87.44 37.74,-88.34 38.09,-89.07 38.52,-89.97 38.96,-90.87 39.18,-91.32 39.63,-92.21 40.08,-93.10 40.54,-93.99 40.78,-94.43 41.24,-95.31 41.48,-95.76" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j5" to="j12" priority="1" numLanes="1" speed="13.89" shape="25.70,4.17,0.10 25.96,4.29,0.10 26.40,4.51,0.10 26.85,4.74,0.10 27.29,4.97,0.10 27.73,5.21,0.10 28.17,5.45,0.10 30.85,6.98,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18" from="j15" to="j11" priority="1" numLanes="1" speed="13.89" shape="-69.81,-34.97,0.07 -91.57,-43.18,0.07" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e19" from="j6" to="j15" priority="1" numLanes="1" speed="13.89" shape="-21.29,-14.51,0.07 -24.09,-15.83,0.07" width="4.01" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25" from="j12" to="j9" priority="1" numLanes="1" speed="13.89" shape="70.27,26.86,0.10 71.17,27.29,0.10 72.08,27.72,0.10 72.98,28.15,0.10 73.89,28.58,0.10 74.79,29.00,0.10 76.15,29.63,0.10 77.06,30.05,0.10 77.97,30.46,0.10 79.43,31.12,0.10 80.35,31.52,0.10 81.26,31.93,0.10 82.18,32.33,0.10 83.55,32.93,0.10 84.93,33.52,0.10 86.31,34.11,0.10 87.70,34.69,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6" from="j1" to="j13" priority="1" numLanes="1" speed="13.89" shape="-5.93,18.00 -8.19,23.12" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e7" from="j13" to="j2" priority="1" numLanes="1" speed="13.89" shape="-21.81,55.50 -22.17,56.43 -22.72,57.83 -23.26,59.23 -23.76,60.51 -24.29,61.92 -24.65,62.85 -25.35,64.72 -25.94,66.31" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="5.54,2.77 3.53,3.26 1.45,3.28 -0.57,2.83 -2.45,1.95 -4.08,0.67 -5.39,-0.94 -6.31,-2.80" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-6.31,-2.80 -6.78,-4.81 -6.80,-6.88 -6.36,-8.90 -5.48,-10.77 -4.20,-12.40 -2.60,-13.71 -0.74,-14.62" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-0.74,-14.62 1.27,-15.11 3.34,-15.13 5.36,-14.69 7.23,-13.81 8.87,-12.54 10.18,-10.94 11.09,-9.08" />
    <edge id="ring3_0" from="ring3" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="11.09,-9.08 11.58,-7.07 11.60,-4.99 11.16,-2.97 10.28,-1.09 9.01,0.55 7.40,1.86 5.54,2.77" />
    <roundabout nodes="ring0 ring1 ring2 ring3" edges="ring0_1 ring1_2 ring2_3 ring3_0" />
</edges>
