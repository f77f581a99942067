<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb7: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e10r" from="j7" to="j6" priority="1" numLanes="1" speed="13.89" shape="6.74,-31.75,0.14 6.72,-31.25,0.14 6.70,-30.75,0.14 6.68,-30.25,0.14 6.65,-29.75,0.14 6.62,-29.25,0.14 6.59,-28.76,0.13 6.56,-28.26,0.10 6.53,-27.76,0.08 6.49,-27.25,0.06 6.45,-26.76,0.04 6.41,-26.26,0.03 6.36,-25.76,0.02 6.31,-25.26,0.01 6.26,-24.77 6.20,-24.27 6.14,-23.77" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e11r" from="ring5" to="j8" priority="1" numLanes="1" speed="13.89" shape="-1.84,-16.74 -2.02,-18.77 -1.76,-19.13 -1.71,-19.19 -1.45,-19.56 -1.22,-19.90 -1.00,-20.26 -0.79,-20.62 -0.59,-20.99 -0.41,-21.37 -0.23,-21.75 -0.06,-22.14 0.10,-22.53 0.24,-22.93 0.38,-23.35 0.45,-23.57 0.54,-24.04 0.61,-24.48 0.67,-24.91 0.69,-25.15 1.21,-30.48" width="5.04" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e15r" from="j15" to="j3" priority="1" numLanes="1" speed="13.89" shape="-31.28,7.65,0.14 -30.34,7.33,0.14 -26.35,5.99,0.14" width="3.72" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j9" to="j14" priority="1" numLanes="1" speed="13.89" shape="-72.75,531.77,0.15 -10.12,94.71,0.15 -9.98,93.72,0.15 -9.08,87.20,0.15 -8.94,86.21,0.15 -8.79,85.22,0.15 -8.64,84.23,0.15 -8.49,83.24,0.15 -8.34,82.25,0.15 -8.19,81.26,0.15 -8.03,80.28,0.15 -7.86,79.29,0.15 -7.70,78.30,0.15 -7.53,77.32,0.15 -7.36,76.33,0.15 -7.18,75.35,0.15 -7.01,74.36,0.15 -6.06,69.20,0.15" width="3.59" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17r" from="j11" to="j13" priority="1" numLanes="1" speed="13.89" shape="81.89,-22.90,0.14 78.73,-21.99,0.14 77.77,-21.71,0.14 75.85,-21.14,0.14 74.89,-20.86,0.14 72.98,-20.28,0.14 66.23,-18.23,0.14 64.79,-17.78,0.14 63.84,-17.49,0.14 61.93,-16.89,0.14 59.86,-16.23,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j14" to="j0" priority="1" numLanes="1" speed="13.89" shape="-1.90,29.34,0.15 -1.84,28.39,0.15 -1.80,27.89,0.15 -1.76,27.39,0.15 -1.71,26.89,0.15 -1.63,26.11,0.15" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e27r" from="j11" to="j10" priority="1" numLanes="1" speed="13.89" shape="81.89,-22.90,0.14 91.80,-25.76,0.14 92.76,-26.04,0.14 93.73,-26.31,0.14 113.78,-31.97,0.14 115.22,-32.37,0.14 116.19,-32.64,0.14 486.54,-134.56,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28r" from="j12" to="j15" priority="1" numLanes="1" speed="13.89" shape="-73.24,22.21,0.14 -71.84,21.68,0.14 -70.90,21.34,0.14 -69.96,20.99,0.14 -69.02,20.65,0.14 -67.61,20.14,0.14 -66.20,19.64,0.14 -65.26,19.30,0.14 -63.84,18.81,0.14 -62.89,18.48,0.14 -61.95,18.16,0.14 -61.00,17.84,0.14 -60.05,17.52,0.14 -59.15,17.22,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e3r" from="j0" to="ring2" priority="1" numLanes="1" speed="13.89" shape="-3.60,25.76 -3.57,25.41 -3.52,24.93 -3.49,24.48 -3.46,23.98 -3.42,23.50 -3.40,23.02 -3.37,22.54 -3.75,22.10 -3.77,22.00 -3.84,21.51 -3.93,21.03 -4.02,20.55 -4.11,20.08 -4.21,19.60 -4.31,19.13 -4.41,18.66 -4.51,18.19 -4.61,17.71 -4.70,17.35 -4.80,17.03 -4.14,14.93" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e5r_0" from="j13" to="j2" priority="1" numLanes="1" speed="13.89" shape="30.94,-6.89,0.14 29.78,-6.52,0.14" width="4.07" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e5r_1" from="j2" to="ring0" priority="1" numLanes="1" speed="13.89" shape="27.97,-3.73 27.34,-3.52 26.87,-3.36 25.94,-3.03 25.42,-2.44 24.52,-2.01 24.07,-1.80 23.69,-1.60 23.34,-1.40 23.00,-1.18 22.67,-0.95 22.34,-0.72 22.03,-0.47 21.73,-0.21 21.45,0.06 21.17,0.33 19.05,0.51" width="4.16" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e7r" from="j3" to="ring4" priority="1" numLanes="1" speed="13.89" shape="-25.56,3.76 -25.31,3.67 -24.86,3.51 -24.40,3.33 -23.94,3.15 -23.48,2.97 -23.02,2.80 -22.59,2.62 -22.14,2.44 -21.68,2.24 -21.24,2.05 -20.88,1.56 -20.45,1.32 -20.03,1.08 -19.61,0.84 -19.19,0.59 -18.67,0.27 -18.31,0.03 -17.97,-0.21 -17.64,-0.46 -17.32,-0.72 -17.01,-1.00 -16.72,-1.28 -16.43,-1.57 -14.38,-1.74" width="3.70" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e9r" from="j4" to="j16" priority="1" numLanes="1" speed="13.89" shape="54.91,-662.26,0.14 9.88,-81.78,0.14 9.32,-74.65,0.14 9.21,-73.29,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12" from="ring6" to="j13" priority="1" numLanes="1" speed="13.89" shape="12.21,-14.05 14.81,-16.03 15.38,-16.30 15.59,-16.15 15.81,-16.00 16.02,-15.85 16.24,-15.71 16.47,-15.57 16.69,-15.43 16.93,-15.29 17.16,-15.16 17.40,-15.03 17.65,-14.91 17.90,-14.79 18.16,-14.68 18.42,-14.57 18.69,-14.47 18.96,-14.37 19.24,-14.29 19.52,-14.21 19.81,-14.14 20.10,-14.08 20.44,-14.03 20.57,-14.00 21.23,-13.97 21.69,-13.96 22.15,-13.94 22.58,-13.94 23.02,-10.52 23.37,-10.57 23.86,-10.64 24.32,-10.71 24.79,-10.79 25.27,-10.88 25.76,-10.97 26.23,-11.05 26.70,-11.15 27.17,-11.25 27.64,-11.35 28.13,-11.46 28.59,-11.57 29.06,-11.68 29.26,-11.73" width="4.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e16" from="j14" to="j9" priority="1" numLanes="1" speed="13.89" shape="-6.06,69.20,0.15 -7.01,74.36,0.15 -7.18,75.35,0.15 -7.36,76.33,0.15 -7.53,77.32,0.15 -7.70,78.30,0.15 -7.86,79.29,0.15 -8.03,80.28,0.15 -8.19,81.26,0.15 -8.34,82.25,0.15 -8.49,83.24,0.15 -8.64,84.23,0.15 -8.79,85.22,0.15 -8.94,86.21,0.15 -9.08,87.20,0.15 -9.98,93.72,0.15 -10.12,94.71,0.15 -72.75,531.77,0.15" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j13" to="j11" priority="1" numLanes="1" speed="13.89" shape="59.86,-16.23,0.14 61.93,-16.89,0.14 63.84,-17.49,0.14 64.79,-17.78,0.14 66.23,-18.23,0.14 72.98,-20.28,0.14 74.89,-20.86,0.14 75.85,-21.14,0.14 77.77,-21.71,0.14 78.73,-21.99,0.14 81.89,-22.90,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18_0" from="j5" to="j14" priority="1" numLanes="1" speed="13.89" shape="1.37,28.95,0.15 1.24,29.66,0.15" width="4.17" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18_1" from="ring1" to="j5" priority="1" numLanes="1" speed="13.89" shape="7.18,15.51 7.48,17.63 7.25,17.97 7.02,18.32 6.81,18.67 6.61,19.03 6.41,19.40 6.23,19.77 6.05,20.15 5.89,20.54 5.74,20.93 5.61,21.30 5.42,21.89 5.13,22.84 4.69,22.81 4.51,23.70 4.31,24.67 4.26,24.91" width="4.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e20" from="j6" to="ring6" priority="1" numLanes="1" speed="13.89" shape="8.47,-22.06 8.46,-21.96 11.70,-22.06 11.97,-20.62 12.07,-20.40 12.18,-20.19 12.28,-20.00 12.38,-19.82 12.48,-19.65 12.58,-19.49 12.67,-19.33 12.76,-19.18 12.85,-19.03 12.93,-18.88 13.02,-18.73 13.09,-18.62 13.18,-18.47 13.26,-18.33 13.35,-18.20 13.44,-18.06 13.53,-17.93 13.63,-17.80 13.73,-17.67 13.83,-17.54 13.94,-17.41 13.48,-16.39 12.21,-14.05" width="5.07" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e22" from="j16" to="j7" priority="1" numLanes="1" speed="13.89" shape="6.90,-36.09,0.14 6.79,-33.19,0.14 6.74,-31.75,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e24" from="j8" to="j16" priority="1" numLanes="1" speed="13.89" shape="3.86,-31.72 3.94,-32.48 3.99,-32.98 4.05,-33.47 4.11,-33.97 4.28,-35.29 4.41,-36.28" width="4.34" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25" from="ring3" to="j1" priority="1" numLanes="1" speed="13.89" shape="-7.73,12.87 -9.74,14.66 -10.78,15.59 -10.95,15.46 -11.13,15.33 -11.31,15.19 -11.49,15.06 -11.67,14.93 -11.86,14.80 -12.06,14.67 -12.26,14.55 -12.46,14.42 -12.67,14.30 -12.88,14.18 -13.11,14.06 -13.34,13.95 -13.57,13.85 -13.81,13.75 -14.06,13.66 -14.32,13.58 -14.58,13.50 -14.88,13.44 -15.62,13.38 -16.08,13.35 -16.56,13.32 -17.03,13.29 -17.50,13.27 -17.99,13.26 -18.51,9.80 -18.97,9.88 -19.46,9.95 -19.93,10.04 -20.42,10.12 -20.89,10.20 -21.39,10.29 -21.85,10.38 -22.34,10.48 -22.81,10.56 -23.28,10.67 -23.69,10.75" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e27" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" shape="486.54,-134.56,0.14 116.19,-32.64,0.14 115.22,-32.37,0.14 113.78,-31.97,0.14 93.73,-26.31,0.14 92.76,-26.04,0.14 91.80,-25.76,0.14 81.89,-22.90,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28" from="j15" to="j12" priority="1" numLanes="1" speed="13.89" shape="-59.15,17.22,0.14 -60.05,17.52,0.14 -61.00,17.84,0.14 -61.95,18.16,0.14 -62.89,18.48,0.14 -63.84,18.81,0.14 -65.26,19.30,0.14 -66.20,19.64,0.14 -67.61,20.14,0.14 -69.02,20.65,0.14 -69.96,20.99,0.14 -70.90,21.34,0.14 -71.84,21.68,0.14 -73.24,22.21,0.14" width="4.63" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e4" from="j1" to="j15" priority="1" numLanes="1" speed="13.89" shape="-25.70,8.90,0.14 -30.57,10.04,0.14" width="4.51" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e9" from="j16" to="j4" priority="1" numLanes="1" speed="13.89" shape="9.21,-73.29,0.14 9.32,-74.65,0.14 9.88,-81.78,0.14 54.91,-662.26,0.14" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="19.05,0.51 18.80,2.53 18.31,4.50 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 10.90,13.87 9.09,14.80 7.18,15.51" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="7.18,15.51 4.93,16.03 2.62,16.23 0.31,16.11 -1.96,15.67 -4.14,14.93" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-4.14,14.93 -6.00,14.01 -7.73,12.87" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="2" speed="8.33" width="4.16" spreadType="center" shape="-6.48,11.21 -7.87,10.02 -9.11,8.67 -10.16,7.17 -11.03,5.55 -11.68,3.84 -12.11,2.06 -12.32,0.24 -12.30,-1.59" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="2" speed="8.33" width="4.16" spreadType="center" shape="-12.30,-1.59 -12.06,-3.40 -11.59,-5.17 -10.90,-6.86 -10.01,-8.46 -8.93,-9.93 -7.67,-11.25 -6.26,-12.41 -4.72,-13.39 -3.06,-14.17 -1.32,-14.73" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-1.84,-16.74 0.23,-17.14 2.34,-17.27 4.44,-17.14 6.52,-16.74 8.52,-16.08 10.43,-15.18 12.21,-14.05" />
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="12.21,-14.05 13.82,-12.71 15.25,-11.18 16.48,-9.48 17.49,-7.64 18.26,-5.70 18.78,-3.67 19.05,-1.59 19.05,0.51" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0" />
</edges>
