<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb7: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e11r" from="ring5" to="j7" priority="1" numLanes="1" speed="13.89" shape="-1.84,-16.74 -1.81,-17.22 -1.75,-17.69 -1.68,-18.15 -1.58,-18.61 -1.46,-19.07 -1.32,-19.52 -1.17,-19.98 -1.00,-20.42 -0.81,-20.87 -0.62,-21.32 -0.41,-21.77 -0.22,-22.22 -0.05,-22.68 0.10,-23.15 0.24,-23.62 0.36,-24.09 0.47,-24.57 0.57,-25.06 0.65,-25.54 0.73,-26.03 0.79,-26.53 0.85,-27.02 0.90,-27.51 0.96,-28.01 1.01,-28.50 1.06,-29.00 1.11,-29.49 1.16,-29.98 1.21,-30.48" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-0.35,-21.92 -0.22,-22.22 -0.05,-22.68 0.10,-23.15 0.24,-23.62 0.36,-24.09 0.47,-24.57 0.57,-25.06 0.65,-25.54 0.73,-26.03 0.79,-26.53 0.85,-27.02 0.90,-27.51 0.96,-28.01 1.01,-28.50 1.06,-29.00 1.11,-29.49 1.14,-29.74" width="3.75" />
    </edge>
    <edge id="e15r" from="j14" to="j3" priority="1" numLanes="1" speed="13.89" shape="-31.28,7.65,0.14 -30.34,7.33,0.14 -26.35,5.99,0.14" width="3.72" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e16r" from="j8" to="j13" priority="1" numLanes="1" speed="13.89" shape="-72.75,531.77,0.15 -10.12,94.71,0.15 -9.98,93.72,0.15 -9.08,87.20,0.15 -8.94,86.21,0.15 -8.79,85.22,0.15 -8.64,84.23,0.15 -8.49,83.24,0.15 -8.34,82.25,0.15 -8.19,81.26,0.15 -8.03,80.28,0.15 -7.86,79.29,0.15 -7.70,78.30,0.15 -7.53,77.32,0.15 -7.36,76.33,0.15 -7.18,75.35,0.15 -7.01,74.36,0.15 -6.06,69.20,0.15" width="3.59" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e17r" from="j10" to="j12" priority="1" numLanes="1" speed="13.89" shape="81.89,-22.90,0.14 78.73,-21.99,0.14 77.77,-21.71,0.14 75.85,-21.14,0.14 74.89,-20.86,0.14 72.98,-20.28,0.14 66.23,-18.23,0.14 64.79,-17.78,0.14 63.84,-17.49,0.14 61.93,-16.89,0.14 59.86,-16.23,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e21r" from="j13" to="j0" priority="1" numLanes="1" speed="13.89" shape="-1.90,29.34,0.15 -1.84,28.39,0.15 -1.80,27.89,0.15 -1.76,27.39,0.15 -1.71,26.89,0.15 -1.63,26.11,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-3.90,29.21 -3.84,28.25 -3.79,27.73 -3.75,27.21 -3.70,26.69 -3.62,25.91" width="3.75" />
    </edge>
    <edge id="e27r" from="j10" to="j9" priority="1" numLanes="1" speed="13.89" shape="81.89,-22.90,0.14 91.80,-25.76,0.14 92.76,-26.04,0.14 93.73,-26.31,0.14 113.78,-31.97,0.14 115.22,-32.37,0.14 116.19,-32.64,0.14 486.54,-134.56,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e28r" from="j11" to="j14" priority="1" numLanes="1" speed="13.89" shape="-73.24,22.21,0.14 -71.84,21.68,0.14 -70.90,21.34,0.14 -69.96,20.99,0.14 -69.02,20.65,0.14 -67.61,20.14,0.14 -66.20,19.64,0.14 -65.26,19.30,0.14 -63.84,18.81,0.14 -62.89,18.48,0.14 -61.95,18.16,0.14 -61.00,17.84,0.14 -60.05,17.52,0.14 -59.15,17.22,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e3r" from="j0" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-3.60,25.76 -3.57,25.27 -3.57,24.80 -3.58,24.32 -3.59,23.85 -3.62,23.37 -3.66,22.90 -3.71,22.43 -3.77,21.96 -3.84,21.49 -3.92,21.02 -4.02,20.56 -4.12,20.09 -4.22,19.63 -4.31,19.16 -4.36,18.69 -4.40,18.22 -4.42,17.75 -4.42,17.28 -4.40,16.81 -4.37,16.34 -4.31,15.87 -4.23,15.40 -4.14,14.93" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-3.60,25.76 -3.57,25.27 -3.57,24.80 -3.58,24.32 -3.59,23.85 -3.62,23.37 -3.66,22.90 -3.71,22.43 -3.77,21.96 -3.84,21.49 -3.92,21.02 -4.02,20.56 -4.09,20.23" width="3.75" />
    </edge>
    <edge id="e5r_0" from="j12" to="j2" priority="1" numLanes="1" speed="13.89" shape="30.94,-6.89,0.14 29.78,-6.52,0.14" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="31.56,-4.95 30.37,-4.57" width="3.75" />
    </edge>
    <edge id="e5r_1" from="j2" to="ring0" priority="1" numLanes="1" speed="13.89" shape="27.97,-3.73 27.53,-3.54 27.09,-3.34 26.65,-3.14 26.22,-2.94 25.79,-2.73 25.37,-2.51 24.95,-2.28 24.54,-2.05 24.13,-1.80 23.74,-1.53 23.34,-1.26 22.94,-1.01 22.53,-0.79 22.12,-0.57 21.70,-0.37 21.27,-0.19 20.84,-0.01 20.40,0.14 19.96,0.28 19.51,0.41 19.05,0.51" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="27.97,-3.73 27.53,-3.54 27.09,-3.34 26.65,-3.14 26.22,-2.94 25.79,-2.73 25.37,-2.51 24.95,-2.28 24.54,-2.05 24.13,-1.80 23.90,-1.64" width="3.75" />
    </edge>
    <edge id="e7r" from="j3" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-25.56,3.76 -25.10,3.58 -24.64,3.41 -24.18,3.23 -23.73,3.04 -23.29,2.84 -22.85,2.63 -22.42,2.41 -21.99,2.19 -21.56,1.96 -21.13,1.73 -20.71,1.49 -20.30,1.24 -19.89,0.98 -19.48,0.71 -19.09,0.43 -18.70,0.14 -18.30,-0.13 -17.88,-0.37 -17.47,-0.60 -17.04,-0.81 -16.62,-1.01 -16.18,-1.19 -15.74,-1.36 -15.30,-1.50 -14.84,-1.63 -14.38,-1.74" width="3.70" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center" />
    <edge id="e9r" from="j4" to="j15" priority="1" numLanes="1" speed="13.89" shape="54.91,-662.26,0.14 9.88,-81.78,0.14 9.32,-74.65,0.14 9.21,-73.29,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e12" from="ring7" to="j12" priority="1" numLanes="1" speed="13.89" shape="16.11,-10.04 16.56,-10.20 17.00,-10.35 17.45,-10.47 17.91,-10.58 18.36,-10.67 18.82,-10.74 19.29,-10.80 19.75,-10.84 20.22,-10.87 20.70,-10.87 21.17,-10.84 21.65,-10.82 22.13,-10.81 22.61,-10.81 23.08,-10.83 23.56,-10.85 24.04,-10.88 24.51,-10.92 24.99,-10.96 25.46,-11.01 25.93,-11.07 26.41,-11.13 26.88,-11.22 27.35,-11.31 27.83,-11.41 28.31,-11.52 28.78,-11.62 29.26,-11.73" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="21.33,-10.83 21.65,-10.82 22.13,-10.81 22.61,-10.81 23.08,-10.83 23.56,-10.85 24.04,-10.88 24.51,-10.92 24.99,-10.96 25.46,-11.01 25.93,-11.07 26.41,-11.13 26.88,-11.22 27.35,-11.31 27.83,-11.41 28.31,-11.52 28.78,-11.62 29.39,-11.76" width="3.75" />
    </edge>
    <edge id="e16" from="j13" to="j8" priority="1" numLanes="1" speed="13.89" shape="-6.06,69.20,0.15 -7.01,74.36,0.15 -7.18,75.35,0.15 -7.36,76.33,0.15 -7.53,77.32,0.15 -7.70,78.30,0.15 -7.86,79.29,0.15 -8.03,80.28,0.15 -8.19,81.26,0.15 -8.34,82.25,0.15 -8.49,83.24,0.15 -8.64,84.23,0.15 -8.79,85.22,0.15 -8.94,86.21,0.15 -9.08,87.20,0.15 -9.98,93.72,0.15 -10.12,94.71,0.15 -72.75,531.77,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-4.09,69.56 -5.04,74.72 -5.21,75.70 -5.39,76.68 -5.56,77.66 -5.73,78.63 -5.89,79.62 -6.06,80.61 -6.21,81.57 -6.36,82.55 -6.51,83.54 -6.66,84.53 -6.81,85.52 -6.96,86.50 -7.10,87.47 -8.00,93.99 -8.14,94.99 -70.77,532.05" width="3.75" />
    </edge>
    <edge id="e17" from="j12" to="j10" priority="1" numLanes="1" speed="13.89" shape="59.86,-16.23,0.14 61.93,-16.89,0.14 63.84,-17.49,0.14 64.79,-17.78,0.14 66.23,-18.23,0.14 72.98,-20.28,0.14 74.89,-20.86,0.14 75.85,-21.14,0.14 77.77,-21.71,0.14 78.73,-21.99,0.14 81.89,-22.90,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e18_0" from="j5" to="j13" priority="1" numLanes="1" speed="13.89" shape="1.37,28.95,0.15 1.24,29.66,0.15" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="3.64,28.15 3.36,29.67" width="3.75" />
    </edge>
    <edge id="e18_1" from="ring1" to="j5" priority="1" numLanes="1" speed="13.89" shape="7.18,15.51 7.18,15.98 7.15,16.44 7.10,16.90 7.03,17.35 6.94,17.80 6.83,18.25 6.70,18.69 6.55,19.13 6.39,19.57 6.21,20.01 6.01,20.44 5.80,20.87 5.59,21.31 5.40,21.74 5.21,22.18 5.04,22.63 4.87,23.08 4.71,23.53 4.56,23.99 4.41,24.45 4.26,24.91" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="5.90,20.67 5.80,20.87 5.59,21.31 5.40,21.74 5.21,22.18 5.04,22.63 4.87,23.08 4.71,23.53 4.56,23.99 4.41,24.45 4.26,24.91" width="3.75" />
    </edge>
    <edge id="e20" from="j6" to="ring6" priority="1" numLanes="1" speed="13.89" shape="8.53,-22.45 8.57,-21.98 8.62,-21.51 8.68,-21.05 8.73,-20.59 8.77,-20.13 8.80,-19.68 8.81,-19.23 8.82,-18.78 8.81,-18.33 8.79,-17.88 8.76,-17.43 8.71,-16.98 8.64,-16.53 8.56,-16.07" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="8.53,-22.45 8.57,-21.98 8.62,-21.51 8.64,-21.38" width="3.75" />
    </edge>
    <edge id="e22" from="j15" to="j6" priority="1" numLanes="1" speed="13.89" shape="6.90,-36.09 6.79,-33.19 6.74,-31.75 6.72,-31.25 6.70,-30.75 6.68,-30.25 6.65,-29.75 6.62,-29.25 6.59,-28.76 6.56,-28.26 6.53,-27.76 6.49,-27.25 6.45,-26.76 6.41,-26.26 6.36,-25.76 6.31,-25.26 6.26,-24.77 6.20,-24.27 6.14,-23.77" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e24" from="j7" to="j15" priority="1" numLanes="1" speed="13.89" shape="3.86,-31.72 3.94,-32.48 3.99,-32.98 4.05,-33.47 4.11,-33.97 4.28,-35.29 4.41,-36.28" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="1.78,-32.69 1.83,-33.22 1.90,-33.73 1.96,-34.24 2.13,-35.57 2.22,-36.27" width="3.75" />
    </edge>
    <edge id="e25" from="ring3" to="j1" priority="1" numLanes="1" speed="13.89" shape="-11.34,9.15 -11.79,9.32 -12.24,9.48 -12.69,9.61 -13.15,9.73 -13.61,9.83 -14.07,9.92 -14.54,9.99 -15.02,10.04 -15.50,10.08 -15.97,10.08 -16.46,10.07 -16.94,10.06 -17.42,10.06 -17.91,10.07 -18.39,10.09 -18.87,10.11 -19.35,10.14 -19.84,10.18 -20.32,10.22 -20.79,10.27 -21.27,10.33 -21.75,10.39 -22.24,10.47 -22.72,10.57 -23.20,10.66 -23.69,10.75" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" shape="-16.64,10.07 -16.94,10.06 -17.42,10.06 -17.91,10.07 -18.39,10.09 -18.87,10.11 -19.35,10.14 -19.84,10.18 -20.32,10.22 -20.79,10.27 -21.27,10.33 -21.75,10.39 -22.24,10.47 -22.72,10.57 -23.03,10.63" width="3.75" />
    </edge>
    <edge id="e27" from="j9" to="j10" priority="1" numLanes="1" speed="13.89" shape="486.54,-134.56,0.14 116.19,-32.64,0.14 115.22,-32.37,0.14 113.78,-31.97,0.14 93.73,-26.31,0.14 92.76,-26.04,0.14 91.80,-25.76,0.14 81.89,-22.90,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="e28" from="j14" to="j11" priority="1" numLanes="1" speed="13.89" shape="-59.15,17.22,0.14 -60.05,17.52,0.14 -61.00,17.84,0.14 -61.95,18.16,0.14 -62.89,18.48,0.14 -63.84,18.81,0.14 -65.26,19.30,0.14 -66.20,19.64,0.14 -67.61,20.14,0.14 -69.02,20.65,0.14 -69.96,20.99,0.14 -70.90,21.34,0.14 -71.84,21.68,0.14 -73.24,22.21,0.14" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-58.42,19.42 -59.31,19.72 -60.26,20.03 -61.21,20.35 -62.14,20.67 -63.08,21.00 -64.49,21.48 -65.42,21.82 -66.83,22.32 -68.23,22.83 -69.16,23.16 -70.10,23.51 -71.03,23.85 -72.42,24.38" width="3.75" />
    </edge>
    <edge id="e4" from="j1" to="j14" priority="1" numLanes="1" speed="13.89" shape="-25.70,8.90,0.14 -30.57,10.04,0.14" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" shape="-25.84,11.25 -29.74,12.16" width="3.75" />
    </edge>
    <edge id="e9" from="j15" to="j4" priority="1" numLanes="1" speed="13.89" shape="9.21,-73.29,0.14 9.32,-74.65,0.14 9.88,-81.78,0.14 54.91,-662.26,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" />
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="19.05,0.51 18.80,2.53 18.31,4.50 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 10.90,13.87 9.09,14.80 7.18,15.51">
        <lane index="0" shape="18.24,4.69 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 11.02,13.79" width="3.75" />
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="7.18,15.51 4.93,16.03 2.62,16.23 0.31,16.11 -1.96,15.67 -4.14,14.93">
        <lane index="0" shape="5.23,16.37 5.03,16.36" width="3.75" />
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="2" speed="8.33" spreadType="center" shape="-3.34,13.01 -5.17,12.09 -6.85,10.92 -8.35,9.54 -9.65,7.95">
        <lane index="0" shape="-7.85,12.51 -8.02,12.39 -8.14,12.28" width="3.75" />
        <lane index="1" shape="-5.59,9.52 -5.74,9.39" width="3.75" />
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="2" speed="8.33" spreadType="center" shape="-9.65,7.95 -10.70,6.23 -11.50,4.38 -12.04,2.43 -12.31,0.43 -12.30,-1.59">
        <lane index="0" shape="-13.58,3.90 -13.66,3.61" width="3.75" />
        <lane index="1" shape="-10.09,2.81 -10.12,2.61" width="3.75" />
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="2" speed="8.33" spreadType="center" shape="-12.30,-1.59 -12.06,-3.40 -11.59,-5.17 -10.90,-6.86 -10.01,-8.46 -8.93,-9.93 -7.67,-11.25 -6.26,-12.41 -4.72,-13.39 -3.06,-14.17 -1.32,-14.73">
        <lane index="0" shape="-13.45,-5.48 -13.38,-5.76 -12.60,-7.67 -11.59,-9.48 -10.37,-11.14 -8.95,-12.63 -7.36,-13.93 -5.93,-14.84" width="3.75" />
        <lane index="1" shape="-9.62,-5.03 -9.20,-6.05 -8.43,-7.44 -7.49,-8.72 -6.39,-9.87 -5.16,-10.89 -4.81,-11.11" width="3.75" />
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="-1.84,-16.74 0.24,-17.14 2.35,-17.27 4.47,-17.13 6.55,-16.73 8.56,-16.07">
        <lane index="0" shape="6.89,-15.94 7.09,-15.91" width="3.75" />
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="8.56,-16.07 10.76,-15.00 12.78,-13.61 14.58,-11.95 16.11,-10.04">
        <lane index="0" shape="12.88,-13.52 13.19,-13.23" width="3.75" />
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" spreadType="center" shape="16.11,-10.04 17.26,-8.12 18.13,-6.08 18.73,-3.93 19.04,-1.72 19.05,0.51">
        <lane index="0" shape="18.41,-5.09 18.44,-4.97" width="3.75" />
    </edge>
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
