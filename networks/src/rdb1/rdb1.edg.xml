<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb1: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-28.65,-32.68,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e0r" from="j13" to="j3" priority="1" numLanes="1" speed="13.89" shape="-16.47,37.89,0.15 -22.55,52.75,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-14.16,38.83 -20.24,53.69" width="3.75" />
    </edge>
    <edge id="e10r" from="j4" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -4.94,-18.56 -4.55,-18.29 -4.16,-18.03 -3.78,-17.77 -3.41,-17.49 -3.06,-17.20 -2.72,-16.91 -2.39,-16.60 -2.08,-16.27 -1.78,-15.94 -1.50,-15.58 -1.24,-15.21 -0.99,-14.82 -0.75,-14.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -4.94,-18.56 -4.55,-18.29 -4.33,-18.15" width="3.75" />
    </edge>
    <edge id="e12r" from="j5" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.65,11.93 -8.63,11.44 -8.61,10.95 -8.58,10.47 -8.54,9.99 -8.48,9.52 -8.41,9.06 -8.32,8.59 -8.21,8.14 -8.08,7.69 -7.94,7.24 -7.77,6.80 -7.57,6.36" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.65,11.93 -8.63,11.53" width="3.75" />
    </edge>
    <edge id="e13r" from="ring6" to="j10" priority="1" numLanes="1" speed="13.89" shape="15.85,-6.70 16.32,-6.69 16.78,-6.65 17.23,-6.59 17.68,-6.51 18.12,-6.41 18.55,-6.29 18.98,-6.16 19.41,-6.02 19.84,-5.86 20.27,-5.68 20.69,-5.50 21.12,-5.31 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.80,-4.40 24.27,-4.28" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="20.92,-5.40 21.12,-5.31 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.59,-4.46" width="3.75" />
    </edge>
    <edge id="e15r" from="j16" to="j6" priority="1" numLanes="1" speed="13.89" shape="36.02,2.95 35.57,2.86 35.56,2.86 35.07,2.76 34.58,2.66 34.09,2.55 32.23,2.14 31.75,2.03 31.12,1.90 30.36,1.74 29.87,1.65 29.20,1.53 28.71,1.44 28.21,1.37 27.72,1.31 27.00,1.24" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="35.64,4.92 35.17,4.83 34.67,4.72 34.16,4.62 33.66,4.51 31.80,4.10 31.33,3.99 30.71,3.86 29.97,3.71 29.51,3.62 28.84,3.50 28.39,3.42 27.95,3.36 27.51,3.30 27.26,3.28" width="3.75" />
    </edge>
    <edge id="e16r" from="j14" to="j4" priority="1" numLanes="1" speed="13.89" shape="-22.01,-36.90 -10.11,-23.16" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-22.01,-36.90 -10.11,-23.16" width="3.75" />
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" numLanes="1" speed="13.89" shape="10.84,-22.03 10.83,-21.55 10.82,-21.06 10.81,-20.58 10.81,-20.10 10.82,-19.62 10.83,-19.15 10.85,-18.68 10.88,-18.20 10.90,-17.73 10.91,-17.26 10.90,-16.80 10.88,-16.34 10.85,-15.88 10.80,-15.42 10.73,-14.96 10.65,-14.51 10.54,-14.05 10.42,-13.60 10.28,-13.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="10.83,-21.31 10.82,-21.06 10.81,-20.58 10.81,-20.10 10.82,-19.62 10.83,-19.15 10.85,-18.68 10.87,-18.32" width="3.75" />
    </edge>
    <edge id="e22r" from="j13" to="j5" priority="1" numLanes="1" speed="13.89" shape="-11.22,25.27 -11.01,24.78 -10.76,24.19 -10.36,23.27 -9.95,22.36 -9.69,21.77 -9.28,20.86 -8.87,19.95 -8.45,19.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-12.98,24.52 -12.77,24.03 -12.51,23.43 -12.11,22.50 -11.69,21.58 -11.43,20.99 -11.02,20.08 -10.61,19.15 -10.18,18.24" width="3.75" />
    </edge>
    <edge id="e27r" from="j9" to="j13" priority="1" numLanes="1" speed="13.89" shape="-5.01,18.39 -5.23,18.84 -5.46,19.29 -6.01,20.37 -6.04,20.44 -7.77,23.85 -8.01,24.29 -8.28,24.71 -8.47,24.97 -8.77,25.37 -9.09,25.76 -9.53,26.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-4.20,21.35 -5.94,24.78 -6.24,25.34 -6.58,25.86 -6.82,26.19 -7.15,26.64 -7.38,26.92" width="3.75" />
    </edge>
    <edge id="e33r" from="j11" to="j16" priority="1" numLanes="1" speed="13.89" shape="31.41,-0.52,0.15 32.02,-0.39,0.15 32.50,-0.27,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.31,0.93,0.15 36.61,1.05,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="33.30,-2.17 33.48,-2.13 34.04,-1.97 34.52,-1.83 35.04,-1.68 35.55,-1.50 36.05,-1.34 36.55,-1.16 36.81,-1.06" width="3.75" />
    </edge>
    <edge id="e36r" from="j16" to="j8" priority="1" numLanes="1" speed="13.89" shape="61.16,12.19,0.15 81.78,20.46,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="62.18,9.64 82.80,17.91" width="3.75" />
    </edge>
    <edge id="e38r" from="ring1" to="j9" priority="1" numLanes="1" speed="13.89" shape="2.64,11.92 2.44,12.35 2.23,12.77 1.99,13.17 1.75,13.56 1.48,13.94 1.20,14.31 0.91,14.67 0.61,15.02 0.30,15.37 -0.03,15.71 -0.36,16.04 -0.71,16.37 -1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-0.46,16.13 -0.71,16.37 -1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15" width="3.75" />
    </edge>
    <edge id="e40r" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" shape="25.29,-1.82,0.15 26.78,-1.51,0.15 29.84,-0.86,0.15 31.41,-0.52,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="26.41,-3.78 27.22,-3.61 30.29,-2.96 30.40,-2.94" width="3.75" />
    </edge>
    <edge id="e7r" from="j2" to="j1" priority="1" numLanes="1" speed="13.89" shape="68.38,-1.52,0.15 68.65,-1.94,0.15 68.93,-2.36,0.15 69.20,-2.78,0.15 69.47,-3.20,0.15 69.73,-3.62,0.15 70.00,-4.05,0.15 70.26,-4.47,0.15 70.52,-4.90,0.15 70.77,-5.33,0.15 71.03,-5.76,0.15 71.28,-6.19,0.15 71.53,-6.62,0.15 71.78,-7.06,0.15 72.02,-7.49,0.15 72.27,-7.93,0.15 72.51,-8.37,0.15 72.75,-8.81,0.15 72.99,-9.25,0.15 73.22,-9.69,0.15 73.45,-10.13,0.15 73.68,-10.58,0.15 73.91,-11.02,0.15 74.13,-11.47,0.15 74.36,-11.92,0.15 74.58,-12.36,0.15 74.80,-12.81,0.15 75.01,-13.27,0.15 75.23,-13.72,0.15 75.44,-14.17,0.15 75.65,-14.63,0.15 75.85,-15.08,0.15 78.00,-19.88,0.15 78.21,-20.33,0.15 78.43,-20.79,0.15 78.64,-21.24,0.15 78.87,-21.68,0.15 79.10,-22.13,0.15 79.34,-22.57,0.15 79.58,-23.00,0.15 79.83,-23.44,0.15 80.08,-23.87,0.15 80.34,-24.30,0.15 80.60,-24.72,0.15 80.87,-25.14,0.15 81.15,-25.56,0.15 81.43,-25.97,0.15 81.71,-26.38,0.15 82.01,-26.79,0.15 82.30,-27.19,0.15 82.60,-27.59,0.15 82.91,-27.99,0.15 83.22,-28.38,0.15 83.54,-28.76,0.15 83.86,-29.15,0.15 84.19,-29.52,0.15 84.52,-29.90,0.15 84.86,-30.27,0.15 85.20,-30.63,0.15 85.54,-30.99,0.15 85.89,-31.35,0.15 86.25,-31.70,0.15 86.61,-32.05,0.15 86.97,-32.39,0.15 87.29,-32.68,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="65.24,-5.36 65.50,-5.76 65.72,-6.12 65.99,-6.55 66.23,-6.94 66.46,-7.31 66.71,-7.74 66.97,-8.17 67.20,-8.56 67.43,-8.97 67.66,-9.38 67.90,-9.81 68.14,-10.23 68.36,-10.63 68.60,-11.07 68.82,-11.48 69.03,-11.88 69.25,-12.30 69.48,-12.75 69.69,-13.15 69.90,-13.58 70.14,-14.05 70.34,-14.45 70.53,-14.83 70.74,-15.29 70.97,-15.76 71.15,-16.15 71.34,-16.57 71.54,-17.01 73.69,-21.82 73.94,-22.35 74.16,-22.81 74.40,-23.33 74.67,-23.85 74.92,-24.34 75.20,-24.85 75.46,-25.32 75.73,-25.79 76.02,-26.28 76.31,-26.77 76.60,-27.24 76.92,-27.73 77.23,-28.20 77.53,-28.63 77.85,-29.11 78.19,-29.57 78.50,-29.99 78.84,-30.45 79.19,-30.91 79.56,-31.37 79.91,-31.78 80.27,-32.22 80.64,-32.64 81.00,-33.05 81.40,-33.49 81.76,-33.87 82.13,-34.26 82.55,-34.69 82.96,-35.09 83.34,-35.46 83.76,-35.86 84.12,-36.18" width="3.75" />
    </edge>
    <edge id="e9r" from="j16" to="j2" priority="1" numLanes="1" speed="13.89" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 67.53,-0.24,0.15 68.38,-1.52,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="60.55,0.93 60.91,0.67 61.19,0.46 61.49,0.22 61.78,-0.03 62.06,-0.29 62.36,-0.56 62.64,-0.84 62.87,-1.09 63.12,-1.38 63.39,-1.69 63.59,-1.94 63.76,-2.20 64.02,-2.58" width="3.75" />
    </edge>
    <edge id="e0" from="j3" to="j13" priority="1" numLanes="1" speed="13.89" shape="-22.55,52.75,0.15 -16.47,37.89,0.15" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e25" from="j6" to="ring0" priority="1" numLanes="1" speed="13.89" shape="25.39,3.27 24.90,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.04,3.82 20.57,3.96 20.10,4.09 19.64,4.21 19.17,4.32 18.71,4.41 18.24,4.49 17.77,4.55 17.31,4.59 16.84,4.61 16.36,4.61 15.89,4.59 15.41,4.54" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="24.94,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.04,3.82 20.57,3.96" width="3.75" />
    </edge>
    <edge id="e30" from="j12" to="j0" priority="1" numLanes="1" speed="13.89" shape="-4.17,-32.60 1.74,-30.81 2.21,-30.67 2.69,-30.51 3.16,-30.36 3.63,-30.19 4.10,-30.02 4.57,-29.85 5.53,-29.48 5.90,-29.27 6.25,-28.93 6.49,-28.55 6.70,-28.10 6.85,-27.67 7.24,-26.56 7.40,-26.08 7.51,-25.60 7.60,-25.11 7.65,-24.61 7.67,-24.11 7.66,-23.66" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-3.29,-35.49 2.61,-33.70 3.12,-33.55 3.63,-33.38 4.13,-33.22 4.66,-33.03 5.13,-32.86 5.64,-32.68 6.74,-32.25 7.73,-31.71 8.61,-30.85 9.14,-29.99 9.50,-29.24 9.70,-28.67 10.09,-27.55 10.31,-26.90 10.47,-26.21 10.59,-25.53 10.66,-24.82 10.68,-24.32" width="3.75" />
    </edge>
    <edge id="e32" from="ring3" to="j7" priority="1" numLanes="1" speed="13.89" shape="-8.41,-8.16 -8.75,-8.50 -9.06,-8.85 -9.37,-9.22 -9.65,-9.59 -9.92,-9.98 -10.18,-10.38 -10.43,-10.78 -10.66,-11.19 -10.89,-11.62 -11.09,-12.06 -11.28,-12.51 -11.46,-12.96 -11.64,-13.41 -11.82,-13.87 -12.00,-14.32 -12.18,-14.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-10.95,-11.69 -11.03,-11.88" width="3.75" />
    </edge>
    <edge id="e35" from="j7" to="j15" priority="1" numLanes="2" speed="13.89" shape="-14.39,-18.80 -14.73,-19.34 -24.96,-34.28" spreadType="center">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.75" shape="-17.64,-21.44 -25.95,-33.60" />
        <lane index="1" allow="emergency authority" width="0.22" shape="-16.04,-22.63 -24.32,-34.71" />
    </edge>
    <edge id="e36" from="j8" to="j16" priority="1" numLanes="1" speed="13.89" shape="81.78,20.46,0.15 61.16,12.19,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="80.89,22.68 60.27,14.41" width="3.75" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="15.41,4.54 14.24,6.44 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.87,11.86 2.64,11.92">
        <lane index="0" shape="13.15,7.70 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 6.62,11.52" width="3.75" />
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="2.64,11.92 0.66,11.67 -1.27,11.12 -3.09,10.30 -4.78,9.21 -6.28,7.89 -7.57,6.36">
        <lane index="0" shape="-2.94,10.37 -3.09,10.30 -3.37,10.12" width="3.75" />
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="-7.57,6.36 -8.71,4.49 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.90,-4.05 -9.33,-6.16 -8.41,-8.16">
        <lane index="0" shape="-9.02,3.72 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.91,-3.99" width="3.75" />
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="-8.41,-8.16 -7.29,-9.84 -5.93,-11.34 -4.37,-12.62 -2.62,-13.66 -0.75,-14.42">
        <lane index="0" shape="-5.15,-11.98 -5.00,-12.11" width="3.75" />
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="-0.75,-14.42 1.48,-14.92 3.76,-15.05 6.03,-14.79 8.22,-14.15 10.28,-13.15">
        <lane index="0" shape="3.63,-15.04 3.76,-15.05 3.90,-15.03" width="3.75" />
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="10.28,-13.15 12.04,-11.90 13.59,-10.38 14.86,-8.63 15.85,-6.70">
        <lane index="0" shape="14.10,-9.68 14.22,-9.51" width="3.75" />
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="15.85,-6.70 16.54,-4.49 16.85,-2.19 16.76,0.12 16.27,2.39 15.41,4.54">
        <lane index="0" shape="16.80,-0.99 16.80,-0.89" width="3.75" />
    </edge>
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0" />
</edges>
