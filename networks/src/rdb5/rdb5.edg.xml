<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb5: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-91.57,-95.76,87.70,66.31" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.39882446149754 +lon_0=10.72527927814298 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e10r" from="j16" to="j8" priority="1" numLanes="1" speed="13.89" shape="-23.32,-17.67,0.07 -20.36,-16.59,0.07" width="3.51" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13r" from="ring2" to="j5" priority="1" numLanes="1" speed="13.89" shape="-0.74,-14.62 -2.04,-17.62 -2.50,-19.87 -2.10,-20.03 -1.71,-20.21 -1.33,-20.38 -0.94,-20.57 -0.55,-20.75 -0.17,-20.95 0.21,-21.15 0.59,-21.36 0.96,-21.57 1.33,-21.79 1.70,-22.02 2.07,-22.25 2.43,-22.50 2.79,-22.75 3.15,-23.02 3.37,-23.18 3.73,-23.46 4.07,-23.74 4.41,-24.03 4.74,-24.33 5.06,-24.64 5.37,-24.96 5.68,-25.28 5.98,-25.61 6.28,-25.96 6.56,-26.31 6.74,-26.55 6.83,-26.67 6.98,-26.83 7.22,-27.24 7.45,-27.66 7.67,-28.05 7.86,-28.44 8.05,-28.86 8.16,-29.10" width="4.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e15r" from="j15" to="j0" priority="1" numLanes="1" speed="13.89" shape="16.54,-37.12 14.96,-33.04" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j11" to="j15" priority="1" numLanes="1" speed="13.89" shape="41.48,-95.76 41.24,-95.31 40.78,-94.43 40.54,-93.99 40.08,-93.10 39.63,-92.21 39.18,-91.32 38.96,-90.87 38.52,-89.97 38.09,-89.07 37.74,-88.34 37.32,-87.44 36.90,-86.53 36.48,-85.62 36.28,-85.16 35.88,-84.25 35.48,-83.33 35.28,-82.87 34.89,-81.95 34.02,-79.88" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j12" to="j16" priority="1" numLanes="1" speed="13.89" shape="-91.57,-43.18,0.07 -69.81,-34.97,0.07" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j13" to="j9" priority="1" numLanes="1" speed="13.89" shape="29.99,8.78,0.10 27.52,7.81,0.10 27.05,7.62,0.10 26.59,7.43,0.10 26.13,7.23,0.10 25.67,7.03,0.10 25.22,6.82,0.10 24.77,6.61,0.10 24.61,6.53,0.10" width="3.52" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j8" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-18.43,-17.77 -18.27,-17.72 -17.82,-17.59 -17.35,-17.46 -16.90,-17.33 -16.46,-17.22 -15.97,-17.11 -15.82,-17.28 -15.34,-17.22 -14.87,-17.18 -14.40,-17.15 -13.94,-17.12 -13.47,-17.11 -13.00,-17.11 -12.53,-17.11 -12.07,-17.13 -11.59,-17.15 -11.48,-17.16 -11.02,-17.19 -10.58,-17.24 -10.15,-17.30 -9.72,-17.37 -9.29,-17.45 -8.87,-17.54 -8.45,-17.64 -8.04,-17.74 -7.63,-17.86 -7.22,-17.98 -6.82,-18.11 -6.42,-18.25 -6.02,-18.39 -5.63,-18.54 -5.24,-18.70 -4.86,-18.86 -4.45,-19.04 -4.31,-19.10 -3.17,-19.59 -1.53,-16.86 -0.74,-14.62" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e24r" from="j9" to="ring0" priority="1" numLanes="1" speed="13.89" shape="22.52,7.49 22.09,7.30 21.64,7.12 21.19,6.94 20.75,6.77 20.31,6.61 19.85,6.44 19.20,6.52 18.72,6.42 18.26,6.33 17.79,6.25 17.32,6.17 16.85,6.11 16.38,6.05 15.90,6.00 15.72,5.99 15.28,5.96 14.87,5.95 14.45,5.96 14.04,5.98 13.64,6.01 13.23,6.06 12.83,6.12 12.44,6.19 12.04,6.27 11.66,6.36 11.28,6.46 10.90,6.58 10.52,6.70 10.16,6.83 9.79,6.96 9.43,7.11 9.08,7.26 7.97,7.74 6.33,5.00 5.54,2.77" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j10" to="j13" priority="1" numLanes="1" speed="13.89" shape="87.70,34.69,0.10 86.31,34.11,0.10 84.93,33.52,0.10 83.55,32.93,0.10 82.18,32.33,0.10 81.26,31.93,0.10 80.35,31.52,0.10 79.43,31.12,0.10 77.97,30.46,0.10 77.06,30.05,0.10 76.15,29.63,0.10 74.79,29.00,0.10 73.89,28.58,0.10 72.98,28.15,0.10 72.08,27.72,0.10 71.17,27.29,0.10 70.27,26.86,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j14" to="j1" priority="1" numLanes="1" speed="13.89" shape="-10.04,22.37 -9.05,19.66 -8.87,19.19 -8.69,18.73 -8.51,18.26 -8.33,17.80 -8.07,17.16" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="ring0" to="j2" priority="1" numLanes="1" speed="13.89" shape="5.54,2.77 6.81,5.78 7.27,8.03 6.88,8.19 6.50,8.37 6.11,8.55 5.73,8.74 5.35,8.93 4.98,9.13 4.61,9.34 4.24,9.55 3.87,9.77 3.51,10.00 3.15,10.24 2.80,10.48 2.45,10.73 2.10,10.99 1.76,11.27 1.53,11.46 1.19,11.75 0.86,12.04 0.54,12.34 0.22,12.65 -0.09,12.97 -0.39,13.29 -0.69,13.63 -0.97,13.97 -1.25,14.31 -1.53,14.68 -1.64,14.83 -1.79,15.04 -1.88,15.13 -2.12,15.55 -2.35,15.95 -2.54,16.32 -2.73,16.71 -2.92,17.13 -3.13,17.60" width="4.79" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e3r" from="j0" to="j4" priority="1" numLanes="1" speed="13.89" shape="14.96,-33.04 13.75,-29.90 13.57,-29.44 13.39,-28.97 13.15,-28.38" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j1" to="ring1" priority="1" numLanes="1" speed="13.89" shape="-9.42,15.14 -9.31,14.83 -9.16,14.40 -9.03,13.98 -8.91,13.54 -8.79,13.08 -8.68,12.63 -8.57,12.18 -8.74,11.98 -8.69,11.50 -8.65,11.05 -8.63,10.60 -8.61,10.14 -8.61,9.69 -8.62,9.24 -8.64,8.78 -8.66,8.36 -8.70,7.92 -8.75,7.48 -8.81,7.05 -8.87,6.62 -8.95,6.19 -9.04,5.77 -9.14,5.35 -9.24,4.93 -9.36,4.52 -9.48,4.11 -9.61,3.70 -9.75,3.30 -9.89,2.90 -10.04,2.50 -10.20,2.11 -10.37,1.72 -10.53,1.34 -11.26,-0.35 -8.53,-2.00 -6.31,-2.80" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e7r" from="j3" to="j14" priority="1" numLanes="1" speed="13.89" shape="-25.94,66.31 -25.35,64.72 -24.65,62.85 -24.29,61.92 -23.76,60.51 -23.26,59.23 -22.72,57.83 -22.17,56.43 -21.81,55.50" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j4" to="ring3" priority="1" numLanes="1" speed="13.89" shape="14.53,-26.32 14.45,-26.10 14.30,-25.67 14.17,-25.23 14.03,-24.77 13.90,-24.33 13.80,-23.89 13.91,-23.59 13.84,-23.12 13.79,-22.66 13.75,-22.21 13.72,-21.75 13.70,-21.29 13.70,-20.84 13.70,-20.38 13.71,-19.91 13.72,-19.77 13.74,-19.31 13.78,-18.88 13.83,-18.46 13.89,-18.03 13.96,-17.61 14.04,-17.19 14.13,-16.78 14.23,-16.37 14.34,-15.96 14.46,-15.56 14.59,-15.16 14.72,-14.76 14.86,-14.37 15.01,-13.98 15.16,-13.59 15.33,-13.21 15.48,-12.87 16.06,-11.50 13.33,-9.86 11.09,-9.08" width="4.06" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e1" from="ring3" to="j6" priority="1" numLanes="1" speed="13.89" shape="11.09,-9.08 14.68,-8.93 16.93,-9.38 17.10,-8.98 17.27,-8.58 17.45,-8.18 17.63,-7.78 17.81,-7.38 18.00,-6.98 18.19,-6.59 18.39,-6.19 18.60,-5.80 18.81,-5.41 19.03,-5.02 19.25,-4.64 19.48,-4.25 19.71,-3.87 19.96,-3.49 20.21,-3.11 20.33,-2.93 20.60,-2.56 20.87,-2.20 21.14,-1.85 21.42,-1.50 21.72,-1.16 22.02,-0.83 22.35,-0.48 21.98,-0.15 22.17,-0.00 22.56,0.29 22.93,0.57 23.30,0.82 23.70,1.09 24.09,1.34 24.48,1.57 24.87,1.80 25.26,2.01 25.69,2.22 26.12,2.43 26.30,2.52" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e11" from="ring1" to="j7" priority="1" numLanes="1" speed="13.89" shape="-6.31,-2.80 -9.60,-2.24 -11.84,-1.77 -12.01,-2.15 -12.18,-2.52 -12.36,-2.90 -12.54,-3.27 -12.73,-3.64 -12.93,-4.00 -13.13,-4.36 -13.35,-4.72 -13.57,-5.08 -13.80,-5.43 -14.04,-5.78 -14.28,-6.12 -14.54,-6.46 -14.80,-6.80 -15.09,-7.13 -15.24,-7.32 -15.51,-7.61 -15.82,-7.94 -16.15,-8.27 -16.48,-8.59 -16.82,-8.91 -17.16,-9.23 -17.51,-9.54 -17.86,-9.84 -18.32,-10.22 -18.08,-10.43 -18.30,-10.56 -18.74,-10.84 -19.13,-11.09 -19.53,-11.32 -19.95,-11.57 -20.35,-11.79 -20.73,-11.99" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e14" from="j5" to="j15" priority="1" numLanes="1" speed="13.89" shape="10.75,-29.57 11.16,-30.48 11.37,-30.94 11.79,-31.84 14.70,-37.91" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16" from="j15" to="j11" priority="1" numLanes="1" speed="13.89" shape="34.02,-79.88 34.89,-81.95 35.28,-82.87 35.48,-83.33 35.88,-84.25 36.28,-85.16 36.48,-85.62 36.90,-86.53 37.32,-87.44 37.74,-88.34 38.09,-89.07 38.52,-89.97 38.96,-90.87 39.18,-91.32 39.63,-92.21 40.08,-93.10 40.54,-93.99 40.78,-94.43 41.24,-95.31 41.48,-95.76" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j6" to="j13" priority="1" numLanes="1" speed="13.89" shape="25.70,4.17,0.10 25.96,4.29,0.10 26.40,4.51,0.10 26.85,4.74,0.10 27.29,4.97,0.10 27.73,5.21,0.10 28.17,5.45,0.10 30.85,6.98,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18" from="j16" to="j12" priority="1" numLanes="1" speed="13.89" shape="-69.81,-34.97,0.07 -91.57,-43.18,0.07" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e19" from="j7" to="j16" priority="1" numLanes="1" speed="13.89" shape="-21.29,-14.51,0.07 -24.09,-15.83,0.07" width="4.01" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25" from="j13" to="j10" priority="1" numLanes="1" speed="13.89" shape="70.27,26.86,0.10 71.17,27.29,0.10 72.08,27.72,0.10 72.98,28.15,0.10 73.89,28.58,0.10 74.79,29.00,0.10 76.15,29.63,0.10 77.06,30.05,0.10 77.97,30.46,0.10 79.43,31.12,0.10 80.35,31.52,0.10 81.26,31.93,0.10 82.18,32.33,0.10 83.55,32.93,0.10 84.93,33.52,0.10 86.31,34.11,0.10 87.70,34.69,0.10" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6" from="j2" to="j14" priority="1" numLanes="1" speed="13.89" shape="-5.93,18.00 -8.19,23.12" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e7" from="j14" to="j3" priority="1" numLanes="1" speed="13.89" shape="-21.81,55.50 -22.17,56.43 -22.72,57.83 -23.26,59.23 -23.76,60.51 -24.29,61.92 -24.65,62.85 -25.35,64.72 -25.94,66.31" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="5.54,2.77 3.53,3.26 1.45,3.28 -0.57,2.83 -2.45,1.95 -4.08,0.67 -5.39,-0.94 -6.31,-2.80" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-6.31,-2.80 -6.78,-4.81 -6.80,-6.88 -6.36,-8.90 -5.48,-10.77 -4.20,-12.40 -2.60,-13.71 -0.74,-14.62" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-0.74,-14.62 1.27,-15.11 3.34,-15.13 5.36,-14.69 7.23,-13.81 8.87,-12.54 10.18,-10.94 11.09,-9.08" />
    <edge id="ring3_0" from="ring3" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="11.09,-9.08 11.58,-7.07 11.60,-4.99 11.16,-2.97 10.28,-1.09 9.01,0.55 7.40,1.86 5.54,2.77" />
    <roundabout nodes="ring0 ring1 ring2 ring3" edges="ring0_1 ring1_2 ring2_3 ring3_0" />
</edges>
