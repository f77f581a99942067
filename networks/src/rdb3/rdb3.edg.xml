<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb3: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-49.79,-68.85,50.57,27.14" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.394037927318 +lon_0=10.73642971457371 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e1r" from="j5" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-43.55,-14.69 -42.35,-14.37 -42.34,-14.36 -41.45,-14.13 -40.96,-14.00 -40.30,-13.84 -39.83,-13.72 -39.37,-13.62 -38.91,-13.51 -38.34,-13.39 -37.86,-13.32 -37.38,-13.26 -36.90,-13.22 -36.42,-13.19 -35.94,-13.16 -35.47,-13.15 -34.99,-13.15 -34.51,-13.15 -34.03,-13.17 -33.55,-13.20 -33.07,-13.23 -32.77,-13.26 -32.60,-13.27 -32.12,-13.32 -31.65,-13.38 -31.18,-13.45 -30.70,-13.52 -30.54,-13.55 -30.24,-13.60 -29.88,-13.66 -29.42,-13.75 -28.96,-13.85 -28.51,-13.95 -28.07,-14.05 -26.14,-12.95" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j1" to="j5" priority="1" numLanes="1" speed="13.89" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j11" to="ring6" priority="1" numLanes="1" speed="13.89" shape="-7.62,-24.57 -7.69,-24.11 -7.62,-23.66 -7.61,-23.17 -7.59,-22.72 -7.55,-22.26 -7.50,-21.81 -7.43,-21.37 -7.35,-20.92 -7.26,-20.48 -7.15,-20.05 -7.03,-19.62 -6.90,-19.19 -6.76,-18.77 -6.61,-18.36 -6.45,-17.95 -6.27,-17.54 -6.14,-17.25 -7.04,-15.32" width="3.29" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e14r" from="j0" to="ring0" priority="1" numLanes="1" speed="13.89" shape="5.56,4.26 5.21,4.18 4.77,4.10 4.32,4.03 3.85,3.97 3.43,4.17 2.95,4.19 2.49,4.23 2.04,4.29 1.59,4.35 1.14,4.44 0.70,4.54 0.26,4.65 -0.18,4.77 -0.60,4.91 -1.04,5.06 -1.33,5.17 -1.78,5.34 -2.23,5.52 -4.24,4.48" width="3.28" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e17r" from="j14" to="j7" priority="1" numLanes="1" speed="13.89" shape="-7.78,-34.44 -7.92,-33.45" width="3.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j2" to="j15" priority="1" numLanes="1" speed="13.89" shape="50.57,15.34 49.16,14.84 48.21,14.51 46.80,14.01 45.38,13.53 44.43,13.21 43.01,12.73 42.06,12.41 38.72,11.31 37.29,10.83 35.87,10.35 34.13,9.76" width="3.99" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j15" to="j0" priority="1" numLanes="1" speed="13.89" shape="12.34,3.95 11.84,3.86 11.35,3.77 10.86,3.69 9.25,3.43 8.76,3.34 8.27,3.24 7.78,3.13 7.36,3.02" width="3.33" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e24r" from="j7" to="j12" priority="1" numLanes="1" speed="13.89" shape="-7.93,-33.35 -8.11,-32.04 -8.25,-31.05 -8.40,-29.87 -8.47,-29.38 -8.54,-28.88 -8.62,-28.39 -8.70,-27.90 -8.78,-27.40" width="3.08" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e27r" from="j12" to="j11" priority="1" numLanes="1" speed="13.89" shape="-8.80,-27.31 -9.18,-25.18" width="2.90" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4r" from="j4" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-31.90,11.59 -30.87,10.24 -30.58,9.85 -30.68,9.70 -30.44,9.28 -30.24,8.88 -30.04,8.47 -29.86,8.05 -29.70,7.63 -29.54,7.21 -29.40,6.79 -29.28,6.36 -29.16,5.93 -29.05,5.47 -29.05,5.43 -28.95,4.96 -28.87,4.52 -27.32,3.19" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j14" to="j3" priority="1" numLanes="1" speed="13.89" shape="-2.01,-63.81 -1.39,-66.45 -1.05,-67.91 -0.84,-68.85" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9r" from="j16" to="j4" priority="1" numLanes="1" speed="13.89" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81" />
    </edge>
    <edge id="e1" from="ring3" to="j5" priority="1" numLanes="1" speed="13.89" shape="-29.26,-5.56 -31.22,-6.04 -31.48,-6.32 -31.76,-6.58 -32.06,-6.83 -32.37,-7.05 -32.70,-7.26 -33.08,-7.46 -33.16,-7.50 -34.22,-7.97 -34.63,-8.20 -35.03,-8.43 -35.44,-8.65 -35.86,-8.86 -36.28,-9.05 -36.71,-9.24 -37.05,-9.38 -39.15,-10.12 -41.16,-10.73 -42.13,-10.99 -43.17,-11.27 -44.38,-11.60" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e10" from="j5" to="j1" priority="1" numLanes="1" speed="13.89" width="3.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e11" from="j13" to="j8" priority="1" numLanes="1" speed="13.89" shape="-11.34,-27.76 -11.28,-27.99 -11.16,-28.47 -11.04,-28.96 -10.93,-29.44 -10.83,-29.93 -10.74,-30.43 -10.67,-30.78 -10.58,-31.27 -10.47,-31.76 -10.37,-32.25 -10.26,-32.73 -10.14,-33.22" width="3.32" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16" from="ring7" to="j6" priority="1" numLanes="1" speed="13.89" shape="-1.59,-6.67 0.52,-6.67 0.83,-6.32 1.14,-5.98 1.46,-5.64 1.79,-5.30 2.13,-4.97 2.24,-4.85 2.58,-4.54 2.90,-4.25 3.24,-3.97 3.59,-3.70 3.95,-3.44 4.32,-3.19 4.70,-2.96 5.06,-2.76 4.86,-2.59 5.14,-2.49 5.58,-2.32 6.00,-2.19 6.44,-2.05 7.16,-1.85" width="3.63" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e18" from="j15" to="j2" priority="1" numLanes="1" speed="13.89" shape="34.13,9.76 35.87,10.35 37.29,10.83 38.72,11.31 42.06,12.41 43.01,12.73 44.43,13.21 45.38,13.53 46.80,14.01 48.21,14.51 49.16,14.84 50.57,15.34" width="4.05" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e19" from="ring1" to="j9" priority="1" numLanes="1" speed="13.89" shape="-18.47,9.60 -19.37,11.67 -19.93,11.85 -20.35,11.99 -20.78,12.13 -21.20,12.29 -21.62,12.45 -22.03,12.63 -22.44,12.81 -22.85,13.01 -23.26,13.21 -23.66,13.42 -24.06,13.65 -24.45,13.88 -24.84,14.13 -25.24,14.39 -25.36,14.47 -25.54,14.24 -25.80,14.47 -26.17,14.82" width="3.84" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e20" from="j6" to="j15" priority="1" numLanes="1" speed="13.89" shape="8.11,0.32 8.59,0.46 9.07,0.61 9.54,0.76 10.02,0.92 10.49,1.09 10.96,1.26 11.42,1.44 11.89,1.63 12.90,2.04" width="3.85" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21" from="j10" to="j17" priority="1" numLanes="1" speed="13.89" shape="-29.24,17.88 -39.84,28.47" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-29.24,17.88 -39.84,28.47" />
    </edge>
    <edge id="e25" from="j8" to="j14" priority="1" numLanes="1" speed="13.89" shape="-10.13,-33.24 -9.74,-34.83" width="3.32" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26" from="j9" to="j10" priority="1" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28" from="ring5" to="j13" priority="1" numLanes="1" speed="13.89" shape="-17.48,-17.88 -17.45,-19.93 -17.16,-20.28 -16.87,-20.63 -16.59,-21.00 -16.49,-21.13 -16.21,-21.51 -15.95,-21.89 -15.69,-22.28 -15.44,-22.67 -15.20,-23.07 -14.97,-23.47 -14.75,-23.88 -14.54,-24.30 -14.33,-24.72 -14.16,-25.11 -14.02,-25.02 -13.93,-25.28 -13.78,-25.75 -13.64,-26.20 -13.52,-26.64 -13.49,-26.78" width="3.63" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e8" from="j3" to="j14" priority="1" numLanes="1" speed="13.89" shape="-0.84,-68.85 -1.05,-67.91 -1.39,-66.45 -2.01,-63.81" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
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
