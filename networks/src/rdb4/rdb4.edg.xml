<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb4: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-42.22,-74.67,76.68,73.55" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.42175972920298 +lon_0=10.83009199220038 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e0r" from="j7" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-2.06,26.67 -2.15,26.19 -2.24,25.70 -2.34,25.22 -2.45,24.75 -2.58,24.28 -2.70,23.81 -2.81,23.34 -2.91,22.87 -2.99,22.41 -3.06,21.94 -3.11,21.48 -3.14,21.02 -3.15,20.55 -3.14,20.09 -3.11,19.62 -3.05,19.15" width="3.96" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j2" to="j9" priority="1" numLanes="1" speed="13.89" shape="-42.22,-0.27,0.12 -38.31,-0.04,0.12 -29.48,0.48,0.12" width="2.85" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j7" to="j0" priority="1" numLanes="1" speed="13.89" shape="-1.56,37.05,0.13 -3.74,45.18,0.13 -8.01,60.97,0.13 -8.54,62.90,0.13 -8.81,63.86,0.13 -9.35,65.79,0.13 -9.76,67.23,0.13 -10.31,69.16,0.13 -11.59,73.55,0.13" width="2.98" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17r" from="j5" to="j8" priority="1" numLanes="1" speed="13.89" shape="9.83,-74.67 9.63,-72.95 9.51,-71.96 9.35,-70.47 9.13,-68.48 8.97,-66.99 8.77,-65.00 8.62,-63.51 8.43,-61.51 8.24,-59.36 8.15,-58.37 8.02,-56.87 7.90,-55.38 7.78,-53.88 7.70,-52.89 7.62,-51.89 7.52,-50.39 7.41,-48.90 7.34,-47.90 7.22,-45.90 6.40,-32.75 6.25,-30.30" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e20r" from="ring7" to="j4" priority="1" numLanes="1" speed="13.89" shape="23.19,-1.70 23.67,-1.67 24.14,-1.63 24.60,-1.56 25.07,-1.47 25.53,-1.37 25.98,-1.25 26.44,-1.12 26.89,-0.97 27.34,-0.80 27.78,-0.62 28.23,-0.43 28.68,-0.23 29.13,-0.05 29.59,0.13 30.05,0.29 30.52,0.45 30.98,0.59 31.45,0.73 31.93,0.86 32.40,0.99 32.88,1.10 33.35,1.20 33.84,1.30 34.32,1.39 34.80,1.47 35.29,1.54 35.78,1.61" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j8" to="ring6" priority="1" numLanes="1" speed="13.89" shape="8.70,-21.95 8.94,-21.53 9.19,-21.11 9.44,-20.70 9.69,-20.29 9.93,-19.88 10.14,-19.47 10.34,-19.05 10.52,-18.63 10.68,-18.21 10.82,-17.77 10.94,-17.34 11.04,-16.89 11.12,-16.44 11.17,-15.97 11.20,-15.50" width="3.61" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e26r" from="j1" to="j6" priority="1" numLanes="1" speed="13.89" shape="60.37,5.31,0.14 62.88,5.48,0.14 67.53,5.79,0.14 76.68,6.43,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j9" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-20.08,-1.96 -19.63,-2.15 -19.19,-2.36 -18.76,-2.57 -18.33,-2.79 -17.91,-3.01 -17.49,-3.25 -17.07,-3.47 -16.65,-3.68 -16.22,-3.86 -15.79,-4.03 -15.36,-4.19 -14.92,-4.32 -14.48,-4.43 -14.03,-4.52 -13.57,-4.60 -13.10,-4.64 -12.63,-4.67" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e5r_0" from="j11" to="ring0" priority="1" numLanes="1" speed="13.89" shape="35.04,3.46 34.58,3.64 34.11,3.83 33.65,4.01 33.19,4.20 32.73,4.38 32.26,4.57 31.80,4.75 31.34,4.94 30.89,5.14 30.43,5.33 29.98,5.54 29.53,5.76 29.09,5.98 28.65,6.21 28.22,6.45 27.80,6.70 27.38,6.96 26.95,7.20 26.52,7.43 26.10,7.64 25.66,7.83 25.22,8.01 24.78,8.16 24.33,8.29 23.87,8.40 23.41,8.48 22.93,8.54 22.45,8.58" width="3.87" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e6r" from="j3" to="j1" priority="1" numLanes="1" speed="13.89" shape="41.89,3.70,0.14 42.39,3.73,0.14 43.39,3.81,0.14 43.88,3.84,0.14 44.88,3.92,0.14 45.88,4.00,0.14 46.38,4.05,0.14 47.37,4.14,0.14 48.37,4.23,0.14 48.87,4.27,0.14 49.86,4.37,0.14 51.71,4.56,0.14 52.70,4.67,0.14 53.20,4.71,0.14 54.19,4.81,0.14 55.19,4.90,0.14 56.19,4.99,0.14 57.18,5.07,0.14 58.18,5.15,0.14 58.68,5.19,0.14 59.68,5.26,0.14 60.37,5.31,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j4" to="j3" priority="1" numLanes="1" speed="13.89" shape="36.80,3.42,0.14 37.30,3.45,0.14 37.80,3.47,0.14 39.15,3.53,0.14 39.65,3.56,0.14 40.15,3.59,0.14 40.65,3.62,0.14 41.89,3.70,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e10" from="j9" to="j2" priority="1" numLanes="1" speed="13.89" shape="-29.48,0.48,0.12 -38.31,-0.04,0.12 -42.22,-0.27,0.12" width="3.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e11" from="ring5" to="j8" priority="1" numLanes="1" speed="13.89" shape="0.52,-16.11 0.54,-16.57 0.59,-17.02 0.67,-17.46 0.76,-17.90 0.87,-18.32 1.01,-18.75 1.16,-19.16 1.33,-19.57 1.52,-19.98 1.73,-20.39 1.95,-20.80 2.18,-21.21 2.41,-21.63 2.63,-22.05 2.84,-22.48" width="4.39" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e12" from="j0" to="j7" priority="1" numLanes="1" speed="13.89" shape="-11.59,73.55,0.13 -10.31,69.16,0.13 -9.76,67.23,0.13 -9.35,65.79,0.13 -8.81,63.86,0.13 -8.54,62.90,0.13 -8.01,60.97,0.13 -3.74,45.18,0.13 -1.56,37.05,0.13" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e20" from="j4" to="j10" priority="1" numLanes="1" speed="13.89" shape="35.58,5.08 35.18,5.06" width="3.46" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e23" from="ring1" to="j7" priority="1" numLanes="1" speed="13.89" shape="6.39,20.82 6.29,21.28 6.17,21.74 6.03,22.18 5.88,22.63 5.70,23.06 5.52,23.49 5.32,23.92 5.10,24.34 4.88,24.76 4.64,25.18 4.38,25.59 4.13,26.01 3.89,26.44 3.66,26.87" width="3.98" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e24" from="j8" to="j5" priority="1" numLanes="1" speed="13.89" shape="6.25,-30.30 6.40,-32.75 7.22,-45.90 7.34,-47.90 7.41,-48.90 7.52,-50.39 7.62,-51.89 7.70,-52.89 7.78,-53.88 7.90,-55.38 8.02,-56.87 8.15,-58.37 8.24,-59.36 8.43,-61.51 8.62,-63.51 8.77,-65.00 8.97,-66.99 9.13,-68.48 9.35,-70.47 9.51,-71.96 9.63,-72.95 9.83,-74.67" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26" from="j6" to="j1" priority="1" numLanes="1" speed="13.89" shape="76.68,6.43,0.14 67.53,5.79,0.14 62.88,5.48,0.14 60.37,5.31,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6" from="j1" to="j3" priority="1" numLanes="1" speed="13.89" shape="60.37,5.31,0.14 59.68,5.26,0.14 58.68,5.19,0.14 58.18,5.15,0.14 57.18,5.07,0.14 56.19,4.99,0.14 55.19,4.90,0.14 54.19,4.81,0.14 53.20,4.71,0.14 52.70,4.67,0.14 51.71,4.56,0.14 49.86,4.37,0.14 48.87,4.27,0.14 48.37,4.23,0.14 47.37,4.14,0.14 46.38,4.05,0.14 45.88,4.00,0.14 44.88,3.92,0.14 43.88,3.84,0.14 43.39,3.81,0.14 42.39,3.73,0.14 41.89,3.70,0.14" width="3.16" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j3" to="j4" priority="1" numLanes="1" speed="13.89" shape="41.89,3.70,0.14 40.65,3.62,0.14 40.15,3.59,0.14 39.65,3.56,0.14 39.15,3.53,0.14 37.80,3.47,0.14 37.30,3.45,0.14 36.80,3.42,0.14" width="3.42" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9" from="ring3" to="j9" priority="1" numLanes="1" speed="13.89" shape="-13.62,5.45 -14.09,5.40 -14.55,5.34 -15.01,5.25 -15.46,5.16 -15.91,5.05 -16.36,4.93 -16.80,4.79 -17.25,4.65 -17.69,4.50 -18.13,4.34 -18.57,4.17 -19.02,4.01 -19.47,3.87 -19.93,3.74 -20.39,3.61 -20.85,3.50 -21.32,3.39 -21.78,3.29 -22.26,3.18 -22.73,3.09 -23.20,2.99 -23.68,2.89" width="4.10" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e20_to_e5r_0" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" spreadType="center" shape="36.20,5.31 35.82,5.30 35.28,5.09 35.03,5.06 34.00,4.99 33.88,4.98 33.42,4.96 33.07,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.70,5.60 29.27,5.77 27.24,6.69" />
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
