<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb4: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-42.22,-74.67,76.68,73.55" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.42175972920298 +lon_0=10.83009199220038 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e0r" from="j9" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-2.06,26.67 -2.09,26.47 -2.23,25.41 -2.31,24.92 -2.33,24.84 -2.42,24.39 -2.52,23.97 -2.64,23.55 -2.77,23.14 -2.91,22.73 -3.06,22.32 -3.23,21.93 -3.41,21.53 -3.60,21.15 -3.05,19.15" width="3.96" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j3" to="j11" priority="1" numLanes="1" speed="13.89" shape="-42.22,-0.27,0.12 -38.31,-0.04,0.12 -29.48,0.48,0.12" width="2.85" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j9" to="j0" priority="1" numLanes="1" speed="13.89" shape="-1.56,37.05,0.13 -3.74,45.18,0.13 -8.01,60.97,0.13 -8.54,62.90,0.13 -8.81,63.86,0.13 -9.35,65.79,0.13 -9.76,67.23,0.13 -10.31,69.16,0.13 -11.59,73.55,0.13" width="2.98" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17r" from="j6" to="j7" priority="1" numLanes="1" speed="13.89" shape="9.83,-74.67,0.06 9.63,-72.95,0.06 9.51,-71.96,0.06 9.35,-70.47,0.06 9.13,-68.48,0.06 8.97,-66.99,0.06 8.77,-65.00,0.06 8.62,-63.51,0.06 8.43,-61.51,0.06 8.24,-59.36,0.06 8.15,-58.37,0.06 8.02,-56.87,0.06 7.90,-55.38,0.06 7.78,-53.88,0.06 7.70,-52.89,0.06 7.62,-51.89,0.06 7.52,-50.39,0.06 7.41,-48.90,0.06 7.34,-47.90,0.06 7.22,-45.90,0.06 6.40,-32.75,0.06" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e20r" from="ring7" to="j5" priority="1" numLanes="1" speed="13.89" shape="23.19,-1.70 25.44,-1.86 25.76,-1.62 26.09,-1.39 26.43,-1.18 26.78,-0.98 27.14,-0.79 27.52,-0.62 28.00,-0.41 28.44,-0.24 28.89,-0.07 29.12,0.02 29.32,0.10 29.77,0.25 30.22,0.41 30.68,0.55 31.13,0.69 31.59,0.82 32.05,0.94 32.51,1.05 32.97,1.16 33.44,1.26 33.91,1.35 34.38,1.43 34.85,1.51 35.39,1.58 35.78,1.61" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e24r" from="j7" to="j10" priority="1" numLanes="1" speed="13.89" shape="6.40,-32.75,0.06 6.25,-30.30,0.06" width="3.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j10" to="ring6" priority="1" numLanes="1" speed="13.89" shape="8.70,-21.95 8.90,-21.53 9.10,-21.14 9.32,-20.77 9.55,-20.41 9.80,-20.04 10.10,-19.63 10.39,-19.24 10.67,-18.86 10.97,-18.48 11.27,-18.11 11.57,-17.74 11.20,-15.50" width="3.61" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j2" to="j8" priority="1" numLanes="1" speed="13.89" shape="60.37,5.31,0.14 62.88,5.48,0.14 67.53,5.79,0.14 76.68,6.43,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j11" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-20.08,-1.96 -19.63,-2.11 -19.40,-2.20 -19.42,-2.23 -18.98,-2.42 -18.58,-2.62 -18.17,-2.83 -17.87,-3.00 -17.46,-3.23 -17.06,-3.47 -16.66,-3.72 -16.27,-3.98 -15.87,-4.24 -15.49,-4.51 -15.11,-4.78 -14.73,-5.06 -12.63,-4.67" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e5r_0" from="j13" to="j1" priority="1" numLanes="1" speed="13.89" shape="27.24,6.69 27.06,6.77" width="3.87" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e5r_1" from="j1" to="ring0" priority="1" numLanes="1" speed="13.89" shape="35.04,3.46 34.85,3.53 29.16,5.81 28.74,6.01 28.37,6.20 28.01,6.41 27.66,6.63 27.30,6.87 26.90,7.17 26.51,7.45 26.13,7.74 25.75,8.03 25.38,8.33 25.01,8.64 24.64,8.94 22.45,8.58" width="3.87" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e6r" from="j4" to="j2" priority="1" numLanes="1" speed="13.89" shape="41.89,3.70,0.14 42.39,3.73,0.14 43.39,3.81,0.14 43.88,3.84,0.14 44.88,3.92,0.14 45.88,4.00,0.14 46.38,4.05,0.14 47.37,4.14,0.14 48.37,4.23,0.14 48.87,4.27,0.14 49.86,4.37,0.14 51.71,4.56,0.14 52.70,4.67,0.14 53.20,4.71,0.14 54.19,4.81,0.14 55.19,4.90,0.14 56.19,4.99,0.14 57.18,5.07,0.14 58.18,5.15,0.14 58.68,5.19,0.14 59.68,5.26,0.14 60.37,5.31,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j5" to="j4" priority="1" numLanes="1" speed="13.89" shape="36.80,3.42,0.14 37.30,3.45,0.14 37.80,3.47,0.14 39.15,3.53,0.14 39.65,3.56,0.14 40.15,3.59,0.14 40.65,3.62,0.14 41.89,3.70,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e10" from="j11" to="j3" priority="1" numLanes="1" speed="13.89" shape="-29.48,0.48,0.12 -38.31,-0.04,0.12 -42.22,-0.27,0.12" width="3.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e11" from="ring5" to="j10" priority="1" numLanes="1" speed="13.89" shape="0.52,-16.11 0.35,-18.34 0.62,-18.66 0.88,-18.99 1.13,-19.33 1.37,-19.68 1.60,-20.04 1.82,-20.40 2.02,-20.77 2.27,-21.24 2.47,-21.63 2.66,-22.05 2.74,-22.19 2.84,-22.48" width="4.39" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e12" from="j0" to="j9" priority="1" numLanes="1" speed="13.89" shape="-11.59,73.55,0.13 -10.31,69.16,0.13 -9.76,67.23,0.13 -9.35,65.79,0.13 -8.81,63.86,0.13 -8.54,62.90,0.13 -8.01,60.97,0.13 -3.74,45.18,0.13 -1.56,37.05,0.13" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j7" to="j6" priority="1" numLanes="1" speed="13.89" shape="6.40,-32.75,0.06 7.22,-45.90,0.06 7.34,-47.90,0.06 7.41,-48.90,0.06 7.52,-50.39,0.06 7.62,-51.89,0.06 7.70,-52.89,0.06 7.78,-53.88,0.06 7.90,-55.38,0.06 8.02,-56.87,0.06 8.15,-58.37,0.06 8.24,-59.36,0.06 8.43,-61.51,0.06 8.62,-63.51,0.06 8.77,-65.00,0.06 8.97,-66.99,0.06 9.13,-68.48,0.06 9.35,-70.47,0.06 9.51,-71.96,0.06 9.63,-72.95,0.06 9.83,-74.67,0.06" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e20" from="j5" to="j12" priority="1" numLanes="1" speed="13.89" shape="35.58,5.08 35.18,5.06" width="3.46" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e23" from="ring1" to="j9" priority="1" numLanes="1" speed="13.89" shape="6.39,20.82 6.25,22.93 5.97,23.23 5.69,23.53 5.43,23.84 5.18,24.16 4.94,24.50 4.71,24.84 4.49,25.20 4.28,25.56 4.09,25.95 3.91,26.31 3.87,26.30 3.66,26.87" width="3.98" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e24" from="j10" to="j7" priority="1" numLanes="1" speed="13.89" shape="6.25,-30.30,0.06 6.40,-32.75,0.06" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26" from="j8" to="j2" priority="1" numLanes="1" speed="13.89" shape="76.68,6.43,0.14 67.53,5.79,0.14 62.88,5.48,0.14 60.37,5.31,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6" from="j2" to="j4" priority="1" numLanes="1" speed="13.89" shape="60.37,5.31,0.14 59.68,5.26,0.14 58.68,5.19,0.14 58.18,5.15,0.14 57.18,5.07,0.14 56.19,4.99,0.14 55.19,4.90,0.14 54.19,4.81,0.14 53.20,4.71,0.14 52.70,4.67,0.14 51.71,4.56,0.14 49.86,4.37,0.14 48.87,4.27,0.14 48.37,4.23,0.14 47.37,4.14,0.14 46.38,4.05,0.14 45.88,4.00,0.14 44.88,3.92,0.14 43.88,3.84,0.14 43.39,3.81,0.14 42.39,3.73,0.14 41.89,3.70,0.14" width="3.16" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j4" to="j5" priority="1" numLanes="1" speed="13.89" shape="41.89,3.70,0.14 40.65,3.62,0.14 40.15,3.59,0.14 39.65,3.56,0.14 39.15,3.53,0.14 37.80,3.47,0.14 37.30,3.45,0.14 36.80,3.42,0.14" width="3.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9" from="ring3" to="j11" priority="1" numLanes="1" speed="13.89" shape="-13.62,5.45 -15.66,5.51 -15.97,5.28 -16.30,5.06 -16.63,4.85 -16.97,4.66 -17.32,4.48 -17.69,4.32 -18.06,4.17 -18.44,4.04 -19.54,3.71 -23.49,2.93 -23.68,2.89" width="4.10" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e20_to_e5r_0" from="j12" to="j13" priority="1" numLanes="1" speed="13.89" spreadType="center" shape="36.20,5.31 35.82,5.30 35.28,5.09 35.03,5.06 34.00,4.99 33.88,4.98 33.42,4.96 33.07,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.70,5.60 29.27,5.77 27.24,6.69" />
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="22.45,8.58 21.60,10.54 20.54,12.39 19.27,14.10 17.82,15.66 16.21,17.05 14.44,18.24 12.55,19.23 10.56,19.99 8.50,20.53 6.39,20.82" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="6.39,20.82 3.97,20.87 1.56,20.60 -0.79,20.02 -3.05,19.15" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-3.05,19.15 -5.03,18.08 -6.86,16.79 -8.53,15.28 -10.01,13.59 -11.27,11.73 -12.30,9.74 -13.09,7.63 -13.62,5.45" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-13.62,5.45 -13.87,3.41 -13.90,1.35 -13.70,-0.70 -13.27,-2.71 -12.63,-4.67" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-12.63,-4.67 -11.80,-6.50 -10.78,-8.24 -9.58,-9.85 -8.21,-11.33 -6.69,-12.65 -5.04,-13.80 -3.27,-14.77 -1.41,-15.54 0.52,-16.11" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="0.52,-16.11 2.66,-16.48 4.82,-16.61 6.98,-16.49 9.12,-16.12 11.20,-15.50" />
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="11.20,-15.50 13.15,-14.67 14.99,-13.62 16.71,-12.38 18.27,-10.94 19.66,-9.34 20.86,-7.60 21.86,-5.72 22.64,-3.75 23.19,-1.70" />
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="23.19,-1.70 23.50,0.36 23.59,2.45 23.43,4.53 23.05,6.58 22.45,8.58" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
