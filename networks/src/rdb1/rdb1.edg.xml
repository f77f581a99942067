<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb1: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-28.65,-32.68,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e0r" from="j18" to="j6" priority="1" numLanes="1" speed="13.89" shape="-16.47,37.89,0.15 -22.55,52.75,0.15" width="4.99" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j7" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-6.85,-19.99 -5.70,-19.03 -4.67,-18.27 -3.90,-17.78 -2.34,-16.84 -2.00,-16.65 -1.67,-16.48 -0.75,-14.42" width="4.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j8" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-10.11,18.09 -10.03,17.93 -9.84,17.50 -9.65,17.07 -9.50,16.67 -9.34,16.22 -9.18,15.79 -9.05,15.36 -9.07,15.14 -8.95,14.68 -8.85,14.24 -8.75,13.79 -8.67,13.35 -8.61,12.90 -8.55,12.45 -8.52,12.00 -8.49,11.55 -8.49,11.09 -8.50,10.64 -8.52,10.19 -8.57,9.74 -8.62,9.36 -8.77,8.36 -7.57,6.36" width="3.82" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e13r" from="ring6" to="j15" priority="1" numLanes="1" speed="13.89" shape="15.85,-6.70 17.92,-7.14 18.25,-6.87 18.59,-6.61 18.94,-6.36 19.29,-6.12 19.66,-5.90 20.03,-5.68 20.42,-5.48 20.81,-5.29 21.21,-5.12 21.62,-4.96 22.03,-4.83 22.45,-4.70 24.06,-4.32 24.27,-4.28" width="4.39" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e15r" from="j21" to="j3" priority="1" numLanes="1" speed="13.89" shape="36.02,2.95,0.18 35.57,2.86,0.18" width="4.01" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j19" to="j7" priority="1" numLanes="1" speed="13.89" shape="-22.01,-36.90 -10.11,-23.16" width="4.27" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-22.01,-36.90 -10.11,-23.16" />
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" numLanes="1" speed="13.89" shape="10.84,-22.03 10.83,-21.85 10.81,-21.39 10.79,-20.78 10.76,-19.68 10.76,-19.23 10.77,-18.78 10.79,-18.34 10.82,-17.89 10.86,-17.44 10.90,-17.00 10.96,-16.56 11.02,-16.12 11.09,-15.68 11.17,-15.24 10.28,-13.15" width="6.53" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j10" to="j18" priority="1" numLanes="1" speed="13.89" shape="-6.04,20.44,0.16 -7.77,23.85,0.16 -8.01,24.29,0.16 -8.28,24.71,0.16 -8.47,24.97,0.16 -8.77,25.37,0.16 -9.09,25.76,0.16 -9.53,26.30,0.16" width="4.11" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e22r" from="j18" to="j9" priority="1" numLanes="1" speed="13.89" shape="-11.22,25.27,0.15 -11.01,24.78,0.15" width="3.67" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e27r" from="j14" to="j10" priority="1" numLanes="1" speed="13.89" shape="-5.01,18.39,0.16 -5.23,18.84,0.16 -5.46,19.29,0.16 -6.01,20.37,0.16" width="4.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="j4" to="j11" priority="1" numLanes="1" speed="13.89" shape="31.12,1.90,0.18 30.36,1.74,0.18 29.87,1.65,0.18 29.20,1.53,0.18 28.71,1.44,0.18 28.21,1.37,0.18 27.72,1.31,0.18 27.00,1.24,0.18" width="4.01" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e33r" from="j16" to="j21" priority="1" numLanes="1" speed="13.89" shape="31.41,-0.52,0.15 32.02,-0.39,0.15 32.50,-0.27,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.31,0.93,0.15 36.61,1.05,0.15" width="4.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e36r" from="j21" to="j13" priority="1" numLanes="1" speed="13.89" shape="61.16,12.19,0.15 81.78,20.46,0.15" width="5.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e38r" from="ring1" to="j14" priority="1" numLanes="1" speed="13.89" shape="2.64,11.92 2.16,14.09 1.80,14.30 1.45,14.53 1.09,14.76 0.75,15.00 0.41,15.26 0.08,15.53 -0.25,15.81 -0.56,16.10 -0.87,16.40 -1.17,16.71 -1.46,17.03 -1.74,17.37 -2.01,17.71 -2.27,18.01 -2.34,18.15" width="4.57" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e40r" from="j15" to="j16" priority="1" numLanes="1" speed="13.89" shape="25.29,-1.82,0.15 26.78,-1.51,0.15 29.84,-0.86,0.15 31.41,-0.52,0.15" width="4.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6r" from="j1" to="j0" priority="1" numLanes="1" speed="13.89" shape="6.85,-27.67 7.24,-26.56 7.40,-26.08 7.51,-25.60 7.60,-25.11 7.65,-24.61 7.67,-24.11 7.66,-23.66" width="6.04" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e7r" from="j5" to="j2" priority="1" numLanes="1" speed="13.89" shape="68.38,-1.52,0.15 68.65,-1.94,0.15 68.93,-2.36,0.15 69.20,-2.78,0.15 69.47,-3.20,0.15 69.73,-3.62,0.15 70.00,-4.05,0.15 70.26,-4.47,0.15 70.52,-4.90,0.15 70.77,-5.33,0.15 71.03,-5.76,0.15 71.28,-6.19,0.15 71.53,-6.62,0.15 71.78,-7.06,0.15 72.02,-7.49,0.15 72.27,-7.93,0.15 72.51,-8.37,0.15 72.75,-8.81,0.15 72.99,-9.25,0.15 73.22,-9.69,0.15 73.45,-10.13,0.15 73.68,-10.58,0.15 73.91,-11.02,0.15 74.13,-11.47,0.15 74.36,-11.92,0.15 74.58,-12.36,0.15 74.80,-12.81,0.15 75.01,-13.27,0.15 75.23,-13.72,0.15 75.44,-14.17,0.15 75.65,-14.63,0.15 75.85,-15.08,0.15 78.00,-19.88,0.15 78.21,-20.33,0.15 78.43,-20.79,0.15 78.64,-21.24,0.15 78.87,-21.68,0.15 79.10,-22.13,0.15 79.34,-22.57,0.15 79.58,-23.00,0.15 79.83,-23.44,0.15 80.08,-23.87,0.15 80.34,-24.30,0.15 80.60,-24.72,0.15 80.87,-25.14,0.15 81.15,-25.56,0.15 81.43,-25.97,0.15 81.71,-26.38,0.15 82.01,-26.79,0.15 82.30,-27.19,0.15 82.60,-27.59,0.15 82.91,-27.99,0.15 83.22,-28.38,0.15 83.54,-28.76,0.15 83.86,-29.15,0.15 84.19,-29.52,0.15 84.52,-29.90,0.15 84.86,-30.27,0.15 85.20,-30.63,0.15 85.54,-30.99,0.15 85.89,-31.35,0.15 86.25,-31.70,0.15 86.61,-32.05,0.15 86.97,-32.39,0.15 87.29,-32.68,0.15" width="9.45" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j3" to="j4" priority="1" numLanes="1" speed="13.89" shape="35.56,2.86,0.18 35.07,2.76,0.18 34.58,2.66,0.18 34.09,2.55,0.18 32.23,2.14,0.18 31.75,2.03,0.18 31.12,1.90,0.18" width="4.01" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9r" from="j21" to="j5" priority="1" numLanes="1" speed="13.89" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 67.53,-0.24,0.15 68.38,-1.52,0.15" width="8.41" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e0" from="j6" to="j18" priority="1" numLanes="1" speed="13.89" shape="-22.55,52.75,0.15 -16.47,37.89,0.15" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j9" to="j8" priority="1" numLanes="1" speed="13.89" shape="-11.01,24.78,0.15 -10.76,24.19,0.15 -10.36,23.27,0.15 -9.95,22.36,0.15 -9.69,21.77,0.15 -9.28,20.86,0.15 -8.87,19.95,0.15 -8.45,19.05,0.15" width="3.82" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25" from="j11" to="ring0" priority="1" numLanes="1" speed="13.89" shape="25.39,3.27 24.88,3.24 24.42,3.23 23.98,3.23 23.55,3.25 23.38,3.27 22.92,3.32 22.48,3.39 22.04,3.47 21.60,3.57 21.17,3.67 20.75,3.80 20.32,3.93 19.91,4.08 19.49,4.24 19.09,4.42 18.69,4.61 18.30,4.81 17.90,5.03 17.62,5.19 15.41,4.54" width="4.31" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e30" from="j17" to="j1" priority="1" numLanes="1" speed="13.89" shape="-4.17,-32.60 1.74,-30.81 2.21,-30.67 2.69,-30.51 3.16,-30.36 3.63,-30.19 4.10,-30.02 4.57,-29.85 5.53,-29.48 5.90,-29.27 6.25,-28.93 6.49,-28.55 6.70,-28.10 6.85,-27.67" width="6.04" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e32" from="ring3" to="j12" priority="1" numLanes="1" speed="13.89" shape="-8.41,-8.16 -10.01,-9.42 -10.11,-9.84 -10.22,-10.26 -10.35,-10.67 -10.48,-11.08 -10.63,-11.49 -10.79,-11.89 -10.97,-12.29 -11.15,-12.68 -11.35,-13.07 -11.56,-13.45 -11.79,-13.82 -12.02,-14.19 -12.27,-14.56 -12.05,-14.62 -12.18,-14.78" width="4.62" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e35" from="j12" to="j20" priority="1" numLanes="2" speed="13.89" shape="-14.39,-18.80 -14.73,-19.34 -24.96,-34.28" spreadType="center">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="4.61" shape="-15.33,-18.04 -15.74,-18.66 -25.87,-33.48" />
        <lane index="1" allow="emergency authority" width="0.22" shape="-13.45,-19.57 -13.73,-20.01 -24.06,-35.08" />
    </edge>
    <edge id="e36" from="j13" to="j21" priority="1" numLanes="1" speed="13.89" shape="81.78,20.46,0.15 61.16,12.19,0.15" width="4.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="15.41,4.54 14.24,6.44 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.87,11.86 2.64,11.92" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="2.64,11.92 0.66,11.67 -1.27,11.12 -3.09,10.30 -4.78,9.21 -6.28,7.89 -7.57,6.36" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-7.57,6.36 -8.71,4.49 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.90,-4.05 -9.33,-6.16 -8.41,-8.16" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-8.41,-8.16 -7.29,-9.84 -5.93,-11.34 -4.37,-12.62 -2.62,-13.66 -0.75,-14.42" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-0.75,-14.42 1.48,-14.92 3.76,-15.05 6.03,-14.79 8.22,-14.15 10.28,-13.15" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="10.28,-13.15 12.04,-11.90 13.59,-10.38 14.86,-8.63 15.85,-6.70" />
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="15.85,-6.70 16.54,-4.49 16.85,-2.19 16.76,0.12 16.27,2.39 15.41,4.54" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0" />
</edges>
