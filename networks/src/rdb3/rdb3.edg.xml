<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb3: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-49.79,-68.85,50.57,27.14" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.394037927318 +lon_0=10.73642971457371 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e1r" from="j5" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-43.55,-14.69 -43.07,-14.56 -42.58,-14.44 -42.10,-14.32 -41.62,-14.19 -41.13,-14.07 -40.65,-13.96 -40.16,-13.85 -39.68,-13.75 -39.19,-13.65 -38.70,-13.57 -38.21,-13.49 -37.72,-13.42 -37.22,-13.37 -36.73,-13.32 -36.24,-13.28 -35.74,-13.26 -35.24,-13.25 -34.75,-13.25 -34.25,-13.26 -33.75,-13.29 -33.26,-13.32 -32.76,-13.36 -32.26,-13.41 -31.77,-13.46 -31.28,-13.53 -30.78,-13.59 -30.30,-13.63 -29.82,-13.65 -29.34,-13.65 -28.87,-13.62 -28.40,-13.57 -27.94,-13.50 -27.49,-13.40 -27.03,-13.28 -26.58,-13.13 -26.14,-12.95" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j1" to="j5" priority="1" numLanes="1" speed="13.89" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j9" to="ring6" priority="1" numLanes="1" speed="13.89" shape="-7.62,-24.57 -7.63,-24.09 -7.62,-23.61 -7.60,-23.13 -7.57,-22.66 -7.52,-22.18 -7.46,-21.71 -7.37,-21.25 -7.27,-20.78 -7.16,-20.32 -7.06,-19.86 -6.97,-19.41 -6.90,-18.95 -6.85,-18.50 -6.81,-18.05 -6.79,-17.59 -6.80,-17.14 -6.82,-16.69 -6.87,-16.23 -6.94,-15.78 -7.04,-15.32" width="3.29" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e14r" from="j0" to="ring0" priority="1" numLanes="1" speed="13.89" shape="5.56,4.26 5.08,4.22 4.60,4.19 4.13,4.17 3.65,4.17 3.18,4.19 2.70,4.23 2.23,4.28 1.77,4.36 1.30,4.46 0.83,4.56 0.37,4.65 -0.10,4.71 -0.56,4.77 -1.02,4.80 -1.48,4.82 -1.94,4.82 -2.40,4.79 -2.86,4.75 -3.32,4.68 -3.78,4.59 -4.24,4.48" width="3.28" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e17r" from="j11" to="j9" priority="1" numLanes="1" speed="13.89" shape="-7.78,-34.44 -7.92,-33.45 -7.93,-33.35 -8.11,-32.04 -8.25,-31.05 -8.40,-29.87 -8.47,-29.38 -8.54,-28.88 -8.62,-28.39 -8.70,-27.90 -8.78,-27.40 -8.80,-27.31 -9.18,-25.18" width="3.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j2" to="j12" priority="1" numLanes="1" speed="13.89" shape="50.57,15.34 49.16,14.84 48.21,14.51 46.80,14.01 45.38,13.53 44.43,13.21 43.01,12.73 42.06,12.41 38.72,11.31 37.29,10.83 35.87,10.35 34.13,9.76" width="3.99" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j12" to="j0" priority="1" numLanes="1" speed="13.89" shape="12.34,3.95 11.84,3.86 11.35,3.77 10.86,3.69 9.25,3.43 8.76,3.34 8.27,3.24 7.78,3.13 7.36,3.02" width="3.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j4" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-31.90,11.59 -31.63,11.18 -31.37,10.77 -31.11,10.35 -30.87,9.92 -30.64,9.49 -30.42,9.06 -30.22,8.62 -30.02,8.17 -29.85,7.72 -29.69,7.26 -29.51,6.81 -29.32,6.37 -29.12,5.94 -28.91,5.51 -28.69,5.10 -28.45,4.70 -28.19,4.30 -27.92,3.92 -27.63,3.55 -27.32,3.19" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j11" to="j3" priority="1" numLanes="1" speed="13.89" shape="-2.01,-63.81 -1.39,-66.45 -1.05,-67.91 -0.84,-68.85" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9r" from="j13" to="j4" priority="1" numLanes="1" speed="13.89" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81" />
    </edge>
    <edge id="e1" from="ring3" to="j5" priority="1" numLanes="1" speed="13.89" shape="-29.26,-5.56 -29.72,-5.73 -30.17,-5.91 -30.62,-6.10 -31.07,-6.29 -31.52,-6.49 -31.96,-6.70 -32.40,-6.92 -32.83,-7.15 -33.26,-7.39 -33.69,-7.63 -34.12,-7.88 -34.55,-8.12 -35.00,-8.34 -35.44,-8.55 -35.90,-8.76 -36.35,-8.96 -36.81,-9.16 -37.27,-9.35 -37.73,-9.54 -38.19,-9.71 -38.66,-9.88 -39.13,-10.05 -39.60,-10.20 -40.07,-10.35 -40.55,-10.50 -41.03,-10.65 -41.50,-10.79 -41.98,-10.93 -42.46,-11.06 -42.94,-11.20 -43.42,-11.33 -43.90,-11.47 -44.38,-11.60" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10" from="j5" to="j1" priority="1" numLanes="1" speed="13.89" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e11" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" shape="-11.34,-27.76 -11.28,-27.99 -11.16,-28.47 -11.04,-28.96 -10.93,-29.44 -10.83,-29.93 -10.74,-30.43 -10.67,-30.78 -10.58,-31.27 -10.47,-31.76 -10.37,-32.25 -10.26,-32.73 -10.14,-33.22 -10.13,-33.24 -9.74,-34.83" width="3.32" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16" from="ring7" to="j6" priority="1" numLanes="1" speed="13.89" shape="-1.59,-6.67 -1.13,-6.55 -0.67,-6.41 -0.23,-6.24 0.20,-6.06 0.62,-5.86 1.03,-5.64 1.43,-5.40 1.83,-5.14 2.22,-4.87 2.61,-4.59 2.99,-4.29 3.36,-3.97 3.75,-3.67 4.14,-3.39 4.55,-3.13 4.96,-2.88 5.38,-2.64 5.82,-2.43 6.26,-2.22 6.71,-2.03 7.16,-1.85" width="3.63" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e18" from="j12" to="j2" priority="1" numLanes="1" speed="13.89" shape="34.13,9.76 35.87,10.35 37.29,10.83 38.72,11.31 42.06,12.41 43.01,12.73 44.43,13.21 45.38,13.53 46.80,14.01 48.21,14.51 49.16,14.84 50.57,15.34" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e19" from="ring1" to="j7" priority="1" numLanes="1" speed="13.89" shape="-18.47,9.60 -18.76,9.97 -19.07,10.33 -19.39,10.66 -19.72,10.98 -20.07,11.27 -20.43,11.56 -20.80,11.83 -21.19,12.08 -21.59,12.32 -22.00,12.55 -22.41,12.77 -22.85,12.97 -23.29,13.16 -23.72,13.36 -24.14,13.57 -24.56,13.80 -24.97,14.04 -25.38,14.29 -25.78,14.55 -26.17,14.82" width="3.84" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e20" from="j6" to="j12" priority="1" numLanes="1" speed="13.89" shape="8.11,0.32 8.59,0.46 9.07,0.61 9.54,0.76 10.02,0.92 10.49,1.09 10.96,1.26 11.42,1.44 11.89,1.63 12.90,2.04" width="3.85" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21" from="j8" to="j14" priority="1" numLanes="1" speed="13.89" shape="-29.24,17.88 -39.84,28.47" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-29.24,17.88 -39.84,28.47" />
    </edge>
    <edge id="e26" from="j7" to="j8" priority="1" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28" from="ring5" to="j10" priority="1" numLanes="1" speed="13.89" shape="-17.48,-17.88 -17.41,-18.34 -17.31,-18.79 -17.19,-19.24 -17.06,-19.67 -16.90,-20.10 -16.73,-20.52 -16.53,-20.93 -16.32,-21.34 -16.10,-21.75 -15.85,-22.15 -15.60,-22.55 -15.33,-22.94 -15.08,-23.34 -14.84,-23.75 -14.62,-24.16 -14.41,-24.58 -14.20,-25.01 -14.01,-25.45 -13.83,-25.88 -13.66,-26.33 -13.49,-26.78" width="3.63" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j3" to="j11" priority="1" numLanes="1" speed="13.89" shape="-0.84,-68.85 -1.05,-67.91 -1.39,-66.45 -2.01,-63.81" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-4.24,4.48 -5.77,6.17 -7.56,7.59 -9.55,8.70 -11.69,9.47 -13.93,9.88 -16.21,9.93 -18.47,9.60" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-18.47,9.60 -20.61,8.93 -22.61,7.92 -24.43,6.60 -26.01,5.02 -27.32,3.19" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-27.32,3.19 -28.34,1.15 -29.01,-1.03 -29.32,-3.28 -29.26,-5.56" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-29.26,-5.56 -28.89,-7.56 -28.24,-9.49 -27.32,-11.30 -26.14,-12.95" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-26.14,-12.95 -24.74,-14.43 -23.13,-15.68 -21.36,-16.69 -19.47,-17.43 -17.48,-17.88" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-17.48,-17.88 -15.28,-18.05 -13.09,-17.86 -10.94,-17.34 -8.91,-16.48 -7.04,-15.32" />
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-7.04,-15.32 -5.45,-13.96 -4.09,-12.37 -2.97,-10.61 -2.14,-8.69 -1.59,-6.67" />
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-1.59,-6.67 -1.35,-4.33 -1.50,-1.97 -2.04,0.32 -2.97,2.50 -4.24,4.48" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
