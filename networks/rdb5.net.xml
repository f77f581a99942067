<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:32.906603+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb5/rdb5.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb5/rdb5.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb5/rdb5.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb5.net.xml.ut57v3ep.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.junctions.keep-clear value="true"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-91.57,-95.76,87.70,66.31" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.39882446149754 +lon_0=10.72527927814298 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="4.00" shape="16.88,-32.46 16.77,-32.18"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.78" width="4.00" shape="-9.70,15.87 -9.42,15.14"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.07" width="3.52" shape="69.52,28.44 68.50,28.22 67.50,27.74 65.62,26.81 55.75,21.94 54.86,21.50 53.97,21.06 53.08,20.63 52.19,20.20 50.84,19.56 49.49,18.93 48.59,18.51 47.69,18.10 46.78,17.68 45.88,17.28 44.97,16.87 43.60,16.27 42.70,15.87 41.78,15.48 40.87,15.09 39.50,14.51 38.58,14.13 37.66,13.75 36.28,13.19 29.35,10.42"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.43" width="3.50" shape="31.37,5.26 33.91,6.71 34.77,7.19 35.20,7.43 36.07,7.92 36.50,8.15 37.38,8.63 38.25,9.10 38.68,9.33 39.56,9.79 40.44,10.25 41.32,10.71 42.21,11.16 42.65,11.38 43.53,11.83 44.42,12.27 67.26,23.45 69.15,24.37 70.13,24.85 71.02,25.28"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.24" width="4.50" shape="-6.04,23.83 -8.26,28.83 -8.66,29.74 -9.45,31.57 -9.85,32.48 -10.63,34.31 -11.22,35.68 -14.42,43.28 -14.80,44.20 -15.38,45.58 -15.76,46.50 -16.13,47.42 -16.70,48.80 -17.44,50.65 -18.13,52.36 -18.91,54.31 -19.13,54.86 -19.71,56.31"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.14" width="4.00" shape="-23.68,54.78 -22.86,52.73 -22.49,51.81 -22.09,50.79 -21.94,50.42 -21.40,49.03 -21.05,48.10 -20.70,47.17 -20.35,46.25 -19.83,44.84 -19.49,43.91 -18.99,42.51 -18.49,41.11 -18.17,40.17 -17.68,38.76 -17.36,37.82 -16.89,36.41 -16.58,35.47 -14.54,29.20 -14.22,28.24 -14.06,27.76 -13.74,26.81 -13.41,25.85 -13.25,25.37 -12.91,24.42 -12.57,23.47 -12.23,22.52 -11.92,21.68"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="46.16" width="4.00" shape="35.63,-79.20 35.06,-77.17 34.25,-75.23 27.20,-58.35 26.82,-57.43 26.06,-55.59 25.68,-54.67 24.94,-52.82 20.93,-42.85 20.38,-41.47 19.65,-39.61 19.11,-38.22 18.41,-36.40"/>
    </edge>
    <edge id=":j15_1" function="internal">
        <lane id=":j15_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="46.37" width="3.50" shape="12.80,-38.57 13.82,-40.70 14.48,-42.06 14.92,-42.97 15.80,-44.77 16.69,-46.57 17.59,-48.36 18.04,-49.26 19.90,-52.93 20.34,-53.82 20.79,-54.71 21.01,-55.15 21.44,-56.04 21.88,-56.93 22.31,-57.83 22.52,-58.27 22.95,-59.17 23.15,-59.62 23.57,-60.52 23.99,-61.42 24.19,-61.87 24.61,-62.77 25.01,-63.68 25.41,-64.58 25.81,-65.49 26.01,-65.95 26.40,-66.86 26.79,-67.77 27.18,-68.68 30.56,-76.78 31.37,-78.71 32.41,-80.56"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.74" width="3.50" shape="-24.70,-13.90 -26.33,-14.66 -27.69,-15.29 -29.50,-16.12 -30.86,-16.73 -31.77,-17.14 -33.14,-17.74 -34.50,-18.34 -36.33,-19.14 -38.16,-19.93 -39.54,-20.51 -41.37,-21.28 -42.29,-21.67 -48.07,-24.06 -48.99,-24.44 -49.91,-24.82 -51.29,-25.38 -52.21,-25.76 -53.60,-26.32 -54.52,-26.68 -56.37,-27.42 -57.76,-27.97 -59.62,-28.69 -60.55,-29.05 -61.47,-29.41 -63.34,-30.12 -64.73,-30.65 -65.66,-31.00 -66.68,-31.38 -68.64,-32.12 -70.43,-33.33"/>
    </edge>
    <edge id=":j16_1" function="internal">
        <lane id=":j16_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.60" width="3.51" shape="-69.19,-36.61 -67.14,-36.10 -65.18,-35.35 -56.06,-31.88 -54.66,-31.35 -32.41,-22.91 -31.02,-22.39 -22.72,-19.32"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.50" shape="-2.82,16.91 -4.17,19.60"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.93" width="4.06" shape="15.29,-28.34 14.28,-25.59"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.00" shape="7.85,-28.42 9.24,-31.08"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.18" width="3.50" shape="26.30,2.52 26.43,2.58,0.10"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.91" width="4.01" shape="-20.15,-11.68 -22.74,-12.98,0.07"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.90" width="3.50" shape="-20.45,-18.49,0.07 -17.71,-17.56"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.90" width="3.50" shape="24.48,8.42,0.10 21.85,7.20"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.12" width="4.00" shape="14.92,5.95 11.18,5.59 7.47,4.83 3.79,3.89 0.12,2.98"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="11.24" width="4.79" shape="9.82,-0.50 8.35,2.35 7.79,4.93 6.99,7.23 4.80,9.23"/>
    </edge>
    <edge id=":ring0_2" function="internal">
        <lane id=":ring0_2_0" index="0" speed="8.33" length="10.93" width="4.00" shape="9.82,-0.50 7.82,1.53 5.53,2.78 2.97,3.27 0.12,2.98"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.93" length="8.25" width="4.00" shape="-2.75,1.71 -5.23,-0.12 -7.24,-1.39 -8.79,-2.07 -9.88,-2.18"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="11.74" width="4.00" shape="-2.75,1.71 -4.87,-0.43 -6.19,-2.89 -6.69,-5.67 -6.39,-8.77"/>
    </edge>
    <edge id=":ring1_2" function="internal">
        <lane id=":ring1_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.33" length="8.16" width="4.00" shape="-9.54,-1.39 -8.68,-2.25 -7.86,-3.77 -7.10,-5.94 -6.39,-8.77"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.36" width="4.00" shape="-9.58,-17.40 -6.00,-17.54 -2.56,-16.89 0.88,-15.86 4.44,-14.89"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="11.56" width="4.33" shape="-5.02,-11.36 -3.49,-14.22 -2.79,-16.87 -1.86,-19.24 0.39,-21.25"/>
    </edge>
    <edge id=":ring2_2" function="internal">
        <lane id=":ring2_2_0" index="0" speed="8.33" length="10.68" width="4.00" shape="-5.02,-11.36 -3.02,-13.37 -0.78,-14.63 1.71,-15.14 4.44,-14.89"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.63" width="4.00" shape="14.10,-16.93 14.38,-13.31 13.80,-9.76 12.62,-6.29 11.11,-2.87"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.54" width="3.50" shape="7.57,-13.55 10.68,-11.52 13.87,-9.70 16.79,-7.66 19.09,-4.91"/>
    </edge>
    <edge id=":ring3_2" function="internal">
        <lane id=":ring3_2_0" index="0" speed="8.22" length="12.28" width="4.00" shape="7.57,-13.55 10.14,-11.06 11.59,-8.45 11.91,-5.72 11.11,-2.87"/>
    </edge>

    <edge id="e1" from="ring3" to="j6" priority="1" spreadType="center" shape="11.09,-9.08 14.68,-8.93 16.93,-9.38 17.10,-8.98 17.27,-8.58 17.45,-8.18 17.63,-7.78 17.81,-7.38 18.00,-6.98 18.19,-6.59 18.39,-6.19 18.60,-5.80 18.81,-5.41 19.03,-5.02 19.25,-4.64 19.48,-4.25 19.71,-3.87 19.96,-3.49 20.21,-3.11 20.33,-2.93 20.60,-2.56 20.87,-2.20 21.14,-1.85 21.42,-1.50 21.72,-1.16 22.02,-0.83 22.35,-0.48 21.98,-0.15 22.17,0.00 22.56,0.29 22.93,0.57 23.30,0.82 23.70,1.09 24.09,1.34 24.48,1.57 24.87,1.80 25.26,2.01 25.69,2.22 26.12,2.43 26.30,2.52">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.10" width="3.50" shape="19.09,-4.91 19.25,-4.64 19.48,-4.25 19.71,-3.87 19.96,-3.49 20.21,-3.11 20.33,-2.93 20.60,-2.56 20.87,-2.20 21.14,-1.85 21.42,-1.50 21.72,-1.16 22.02,-0.83 22.35,-0.48 21.98,-0.15 22.17,0.00 22.56,0.29 22.93,0.57 23.30,0.82 23.70,1.09 24.09,1.34 24.48,1.57 24.87,1.80 25.26,2.01 25.69,2.22 26.12,2.43 26.30,2.52"/>
    </edge>
    <edge id="e10r" from="j16" to="j8" priority="1" shape="-23.32,-17.67,0.07 -20.36,-16.59,0.07">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.41" width="3.51" shape="-22.72,-19.32,0.07 -20.45,-18.49,0.07"/>
    </edge>
    <edge id="e11" from="ring1" to="j7" priority="1" spreadType="center" shape="-6.31,-2.80 -9.60,-2.24 -11.84,-1.77 -12.01,-2.15 -12.18,-2.52 -12.36,-2.90 -12.54,-3.27 -12.73,-3.64 -12.93,-4.00 -13.13,-4.36 -13.35,-4.72 -13.57,-5.08 -13.80,-5.43 -14.04,-5.78 -14.28,-6.12 -14.54,-6.46 -14.80,-6.80 -15.09,-7.13 -15.24,-7.32 -15.51,-7.61 -15.82,-7.94 -16.15,-8.27 -16.48,-8.59 -16.82,-8.91 -17.16,-9.23 -17.51,-9.54 -17.86,-9.84 -18.32,-10.22 -18.08,-10.43 -18.30,-10.56 -18.74,-10.84 -19.13,-11.09 -19.53,-11.32 -19.95,-11.57 -20.35,-11.79 -20.73,-11.99">
        <lane id="e11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.50" width="4.00" shape="-9.88,-2.18 -11.84,-1.77 -12.01,-2.15 -12.18,-2.52 -12.36,-2.90 -12.54,-3.27 -12.73,-3.64 -12.93,-4.00 -13.13,-4.36 -13.35,-4.72 -13.57,-5.08 -13.80,-5.43 -14.04,-5.78 -14.28,-6.12 -14.54,-6.46 -14.80,-6.80 -15.09,-7.13 -15.24,-7.32 -15.51,-7.61 -15.82,-7.94 -16.15,-8.27 -16.48,-8.59 -16.82,-8.91 -17.16,-9.23 -17.51,-9.54 -17.86,-9.84 -18.32,-10.22 -18.08,-10.43 -18.30,-10.56 -18.74,-10.84 -19.13,-11.09 -19.53,-11.32 -19.95,-11.57 -20.15,-11.68"/>
    </edge>
    <edge id="e13r" from="ring2" to="j5" priority="1" spreadType="center" shape="-2.73,-13.76 -2.04,-17.62 -2.50,-19.87 -2.10,-20.03 -1.71,-20.21 -1.33,-20.38 -0.94,-20.57 -0.55,-20.75 -0.17,-20.95 0.21,-21.15 0.59,-21.36 0.96,-21.57 1.33,-21.79 1.70,-22.02 2.07,-22.25 2.43,-22.50 2.79,-22.75 3.15,-23.02 3.37,-23.18 3.73,-23.46 4.07,-23.74 4.41,-24.03 4.74,-24.33 5.06,-24.64 5.37,-24.96 5.68,-25.28 5.98,-25.61 6.28,-25.96 6.56,-26.31 6.74,-26.55 6.83,-26.67 6.98,-26.83 7.22,-27.24 7.45,-27.66 7.67,-28.05 7.86,-28.44 8.05,-28.86 8.16,-29.10">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.51" width="4.33" shape="0.39,-21.25 0.59,-21.36 0.96,-21.57 1.33,-21.79 1.70,-22.02 2.07,-22.25 2.43,-22.50 2.79,-22.75 3.15,-23.02 3.37,-23.18 3.73,-23.46 4.07,-23.74 4.41,-24.03 4.74,-24.33 5.06,-24.64 5.37,-24.96 5.68,-25.28 5.98,-25.61 6.28,-25.96 6.56,-26.31 6.74,-26.55 6.83,-26.67 6.98,-26.83 7.22,-27.24 7.45,-27.66 7.67,-28.05 7.85,-28.42"/>
    </edge>
    <edge id="e14" from="j5" to="j15" priority="1" shape="10.75,-29.57 11.16,-30.48 11.37,-30.94 11.79,-31.84 14.70,-37.91">
        <lane id="e14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.30" width="4.00" shape="9.24,-31.08 9.34,-31.30 9.56,-31.78 9.99,-32.70 12.80,-38.57"/>
    </edge>
    <edge id="e15r" from="j15" to="j0" priority="1" shape="16.54,-37.12 14.96,-33.04">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.22" width="4.00" shape="18.41,-36.40 16.88,-32.46"/>
    </edge>
    <edge id="e16" from="j15" to="j11" priority="1" shape="34.02,-79.88 34.89,-81.95 35.28,-82.87 35.48,-83.33 35.88,-84.25 36.28,-85.16 36.48,-85.62 36.90,-86.53 37.32,-87.44 37.74,-88.34 38.09,-89.07 38.52,-89.97 38.96,-90.87 39.18,-91.32 39.63,-92.21 40.08,-93.10 40.54,-93.99 40.78,-94.43 41.24,-95.31 41.48,-95.76">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.71" width="3.50" shape="32.41,-80.56 33.28,-82.63 33.67,-83.56 33.88,-84.03 34.28,-84.95 34.68,-85.86 34.89,-86.34 35.31,-87.26 35.73,-88.18 36.16,-89.09 36.51,-89.83 36.94,-90.73 37.39,-91.64 37.61,-92.10 38.07,-93.00 38.52,-93.90 38.99,-94.81 39.23,-95.25 39.69,-96.13 39.94,-96.58"/>
    </edge>
    <edge id="e16r" from="j11" to="j15" priority="1" shape="41.48,-95.76 41.24,-95.31 40.78,-94.43 40.54,-93.99 40.08,-93.10 39.63,-92.21 39.18,-91.32 38.96,-90.87 38.52,-89.97 38.09,-89.07 37.74,-88.34 37.32,-87.44 36.90,-86.53 36.48,-85.62 36.28,-85.16 35.88,-84.25 35.48,-83.33 35.28,-82.87 34.89,-81.95 34.02,-79.88">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.39" width="3.50" shape="43.02,-94.94 42.79,-94.49 42.33,-93.61 42.09,-93.17 41.64,-92.30 41.19,-91.42 40.75,-90.54 40.53,-90.10 40.10,-89.21 39.67,-88.31 39.32,-87.59 38.91,-86.70 38.49,-85.80 38.07,-84.90 37.88,-84.46 37.48,-83.55 37.08,-82.63 36.89,-82.18 36.50,-81.27 35.63,-79.20"/>
    </edge>
    <edge id="e17" from="j6" to="j13" priority="1" shape="25.70,4.17,0.10 25.96,4.29,0.10 26.40,4.51,0.10 26.85,4.74,0.10 27.29,4.97,0.10 27.73,5.21,0.10 28.17,5.45,0.10 30.85,6.98,0.10">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.62" width="3.50" shape="26.43,2.58,0.10 26.72,2.72,0.10 27.19,2.95,0.10 27.65,3.19,0.10 28.11,3.43,0.10 28.57,3.67,0.10 29.03,3.93,0.10 31.37,5.26,0.10"/>
    </edge>
    <edge id="e18" from="j16" to="j12" priority="1" shape="-69.81,-34.97,0.07 -91.57,-43.18,0.07">
        <lane id="e18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.26" width="3.50" shape="-70.43,-33.33,0.07 -92.19,-41.54,0.07"/>
    </edge>
    <edge id="e18r" from="j12" to="j16" priority="1" shape="-91.57,-43.18,0.07 -69.81,-34.97,0.07">
        <lane id="e18r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.26" width="3.50" shape="-90.95,-44.82,0.07 -69.19,-36.61,0.07"/>
    </edge>
    <edge id="e19" from="j7" to="j16" priority="1" shape="-21.29,-14.51,0.07 -24.09,-15.83,0.07">
        <lane id="e19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.16" width="4.01" shape="-22.74,-12.98,0.07 -24.70,-13.90,0.07"/>
    </edge>
    <edge id="e21r" from="j8" to="ring2" priority="1" spreadType="center" shape="-18.43,-17.77 -18.27,-17.72 -17.82,-17.59 -17.35,-17.46 -16.90,-17.33 -16.46,-17.22 -15.97,-17.11 -15.82,-17.28 -15.34,-17.22 -14.87,-17.18 -14.40,-17.15 -13.94,-17.12 -13.47,-17.11 -13.00,-17.11 -12.53,-17.11 -12.07,-17.13 -11.59,-17.15 -11.48,-17.16 -11.02,-17.19 -10.58,-17.24 -10.15,-17.30 -9.72,-17.37 -9.29,-17.45 -8.87,-17.54 -8.45,-17.64 -8.04,-17.74 -7.63,-17.86 -7.22,-17.98 -6.82,-18.11 -6.42,-18.25 -6.02,-18.39 -5.63,-18.54 -5.24,-18.70 -4.86,-18.86 -4.45,-19.04 -4.31,-19.10 -3.17,-19.59 -1.53,-16.86 0.91,-15.20">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.29" width="3.50" shape="-17.71,-17.56 -17.35,-17.46 -16.90,-17.33 -16.46,-17.22 -15.97,-17.11 -15.82,-17.28 -15.34,-17.22 -14.87,-17.18 -14.40,-17.15 -13.94,-17.12 -13.47,-17.11 -13.00,-17.11 -12.53,-17.11 -12.07,-17.13 -11.59,-17.15 -11.48,-17.16 -11.02,-17.19 -10.58,-17.24 -10.15,-17.30 -9.72,-17.37 -9.58,-17.40"/>
    </edge>
    <edge id="e24r" from="j9" to="ring0" priority="1" spreadType="center" shape="22.52,7.49 22.09,7.30 21.64,7.12 21.19,6.94 20.75,6.77 20.31,6.61 19.85,6.44 19.20,6.52 18.72,6.42 18.26,6.33 17.79,6.25 17.32,6.17 16.85,6.11 16.38,6.05 15.90,6.00 15.72,5.99 15.28,5.96 14.87,5.95 14.45,5.96 14.04,5.98 13.64,6.01 13.23,6.06 12.83,6.12 12.44,6.19 12.04,6.27 11.66,6.36 11.28,6.46 10.90,6.58 10.52,6.70 10.16,6.83 9.79,6.96 9.43,7.11 9.08,7.26 7.97,7.74 6.33,5.00 3.89,3.35">
        <lane id="e24r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.12" width="3.50" shape="21.85,7.20 21.64,7.12 21.19,6.94 20.75,6.77 20.31,6.61 19.85,6.44 19.20,6.52 18.72,6.42 18.26,6.33 17.79,6.25 17.32,6.17 16.85,6.11 16.38,6.05 15.90,6.00 15.72,5.99 15.28,5.96 14.92,5.95"/>
    </edge>
    <edge id="e25" from="j13" to="j10" priority="1" shape="70.27,26.86,0.10 71.17,27.29,0.10 72.08,27.72,0.10 72.98,28.15,0.10 73.89,28.58,0.10 74.79,29.00,0.10 76.15,29.63,0.10 77.06,30.05,0.10 77.97,30.46,0.10 79.43,31.12,0.10 80.35,31.52,0.10 81.26,31.93,0.10 82.18,32.33,0.10 83.55,32.93,0.10 84.93,33.52,0.10 86.31,34.11,0.10 87.70,34.69,0.10">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.02" width="3.50" shape="71.02,25.28,0.10 71.92,25.71,0.10 72.83,26.14,0.10 73.73,26.57,0.10 74.63,27.00,0.10 75.53,27.41,0.10 76.88,28.04,0.10 77.79,28.46,0.10 78.69,28.87,0.10 80.14,29.52,0.10 81.06,29.92,0.10 81.97,30.33,0.10 82.88,30.73,0.10 84.24,31.32,0.10 85.62,31.91,0.10 86.99,32.50,0.10 88.37,33.07,0.10"/>
    </edge>
    <edge id="e25r" from="j10" to="j13" priority="1" shape="87.70,34.69,0.10 86.31,34.11,0.10 84.93,33.52,0.10 83.55,32.93,0.10 82.18,32.33,0.10 81.26,31.93,0.10 80.35,31.52,0.10 79.43,31.12,0.10 77.97,30.46,0.10 77.06,30.05,0.10 76.15,29.63,0.10 74.79,29.00,0.10 73.89,28.58,0.10 72.98,28.15,0.10 72.08,27.72,0.10 71.17,27.29,0.10 70.27,26.86,0.10">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.20" width="3.50" shape="87.03,36.31,0.10 85.63,35.72,0.10 84.24,35.13,0.10 82.86,34.54,0.10 81.48,33.93,0.10 80.55,33.53,0.10 79.64,33.12,0.10 78.72,32.72,0.10 77.25,32.05,0.10 76.33,31.64,0.10 75.42,31.22,0.10 74.05,30.59,0.10 73.15,30.16,0.10 72.23,29.73,0.10 71.33,29.30,0.10 70.42,28.87,0.10 69.52,28.44,0.10"/>
    </edge>
    <edge id="e26r" from="j14" to="j1" priority="1" shape="-10.04,22.37 -9.05,19.66 -8.87,19.19 -8.69,18.73 -8.51,18.26 -8.33,17.80 -8.07,17.16">
        <lane id="e26r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.22" width="4.00" shape="-11.92,21.68 -10.93,18.97 -10.74,18.47 -10.56,18.01 -10.38,17.54 -10.19,17.06 -9.70,15.87"/>
    </edge>
    <edge id="e29r" from="ring0" to="j2" priority="1" spreadType="center" shape="7.75,1.84 6.81,5.78 7.27,8.03 6.88,8.19 6.50,8.37 6.11,8.55 5.73,8.74 5.35,8.93 4.98,9.13 4.61,9.34 4.24,9.55 3.87,9.77 3.51,10.00 3.15,10.24 2.80,10.48 2.45,10.73 2.10,10.99 1.76,11.27 1.53,11.46 1.19,11.75 0.86,12.04 0.54,12.34 0.22,12.65 -0.09,12.97 -0.39,13.29 -0.69,13.63 -0.97,13.97 -1.25,14.31 -1.53,14.68 -1.64,14.83 -1.79,15.04 -1.88,15.13 -2.12,15.55 -2.35,15.95 -2.54,16.32 -2.73,16.71 -2.92,17.13 -3.13,17.60">
        <lane id="e29r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.01" width="4.79" shape="4.80,9.23 4.61,9.34 4.24,9.55 3.87,9.77 3.51,10.00 3.15,10.24 2.80,10.48 2.45,10.73 2.10,10.99 1.76,11.27 1.53,11.46 1.19,11.75 0.86,12.04 0.54,12.34 0.22,12.65 -0.09,12.97 -0.39,13.29 -0.69,13.63 -0.97,13.97 -1.25,14.31 -1.53,14.68 -1.64,14.83 -1.79,15.04 -1.88,15.13 -2.12,15.55 -2.35,15.95 -2.54,16.32 -2.73,16.71 -2.82,16.91"/>
    </edge>
    <edge id="e2r" from="j13" to="j9" priority="1" shape="29.99,8.78,0.10 27.52,7.81,0.10 27.05,7.62,0.10 26.59,7.43,0.10 26.13,7.23,0.10 25.67,7.03,0.10 24.61,6.53,0.10">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.26" width="3.52" shape="29.35,10.42,0.10 26.87,9.45,0.10 26.38,9.25,0.10 25.90,9.05,0.10 25.43,8.84,0.10 24.93,8.63,0.10 24.48,8.42,0.10"/>
    </edge>
    <edge id="e3r" from="j0" to="j4" priority="1" shape="14.96,-33.04 13.75,-29.90 13.57,-29.44 13.39,-28.97 13.15,-28.38">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.11" width="4.00" shape="16.77,-32.18 15.62,-29.18 15.44,-28.72 15.29,-28.34"/>
    </edge>
    <edge id="e4r" from="j1" to="ring1" priority="1" spreadType="center" shape="-9.42,15.14 -9.31,14.83 -9.16,14.40 -9.03,13.98 -8.91,13.54 -8.79,13.08 -8.68,12.63 -8.57,12.18 -8.74,11.98 -8.69,11.50 -8.65,11.05 -8.63,10.60 -8.61,10.14 -8.61,9.69 -8.62,9.24 -8.64,8.78 -8.66,8.36 -8.70,7.92 -8.75,7.48 -8.81,7.05 -8.87,6.62 -8.95,6.19 -9.04,5.77 -9.14,5.35 -9.24,4.93 -9.36,4.52 -9.48,4.11 -9.61,3.70 -9.75,3.30 -9.89,2.90 -10.04,2.50 -10.20,2.11 -10.37,1.72 -10.53,1.34 -11.26,-0.35 -8.53,-2.00 -6.31,-2.80">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.12" width="4.00" shape="-9.42,15.14 -9.31,14.83 -9.16,14.40 -9.03,13.98 -8.91,13.54 -8.79,13.08 -8.68,12.63 -8.57,12.18 -8.74,11.98 -8.69,11.50 -8.65,11.05 -8.63,10.60 -8.61,10.14 -8.61,9.69 -8.62,9.24 -8.64,8.78 -8.66,8.36 -8.70,7.92 -8.75,7.48 -8.81,7.05 -8.87,6.62 -8.95,6.19 -9.04,5.77 -9.14,5.35 -9.24,4.93 -9.36,4.52 -9.48,4.11 -9.61,3.70 -9.75,3.30 -9.89,2.90 -10.04,2.50 -10.20,2.11 -10.37,1.72 -10.53,1.34 -11.26,-0.35 -9.54,-1.39"/>
    </edge>
    <edge id="e6" from="j2" to="j14" priority="1" shape="-5.93,18.00 -8.19,23.12">
        <lane id="e6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.63" width="4.50" shape="-4.17,19.60 -6.04,23.83"/>
    </edge>
    <edge id="e7" from="j14" to="j3" priority="1" shape="-21.81,55.50 -22.17,56.43 -22.72,57.83 -23.26,59.23 -23.76,60.51 -24.29,61.92 -24.65,62.85 -25.35,64.72 -25.94,66.31">
        <lane id="e7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.54" width="4.50" shape="-19.71,56.31 -20.07,57.25 -20.62,58.65 -21.16,60.04 -21.66,61.31 -22.19,62.72 -22.55,63.65 -23.24,65.51 -23.83,67.09"/>
    </edge>
    <edge id="e7r" from="j3" to="j14" priority="1" shape="-25.94,66.31 -25.35,64.72 -24.65,62.85 -24.29,61.92 -23.76,60.51 -23.26,59.23 -22.72,57.83 -22.17,56.43 -21.81,55.50">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.60" width="4.00" shape="-27.82,65.61 -27.22,64.02 -26.52,62.14 -26.16,61.21 -25.63,59.79 -25.12,58.51 -24.58,57.10 -24.03,55.70 -23.68,54.78"/>
    </edge>
    <edge id="e8r" from="j4" to="ring3" priority="1" spreadType="center" shape="14.53,-26.32 14.45,-26.10 14.30,-25.67 14.17,-25.23 14.03,-24.77 13.90,-24.33 13.80,-23.89 13.91,-23.59 13.84,-23.12 13.79,-22.66 13.75,-22.21 13.72,-21.75 13.70,-21.29 13.70,-20.84 13.70,-20.38 13.71,-19.91 13.72,-19.77 13.74,-19.31 13.78,-18.88 13.83,-18.46 13.89,-18.03 13.96,-17.61 14.04,-17.19 14.13,-16.78 14.23,-16.37 14.34,-15.96 14.46,-15.56 14.59,-15.16 14.72,-14.76 14.86,-14.37 15.01,-13.98 15.16,-13.59 15.33,-13.21 15.48,-12.87 16.06,-11.50 13.33,-9.86 11.09,-9.08">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.79" width="4.06" shape="14.28,-25.59 14.17,-25.23 14.03,-24.77 13.90,-24.33 13.80,-23.89 13.91,-23.59 13.84,-23.12 13.79,-22.66 13.75,-22.21 13.72,-21.75 13.70,-21.29 13.70,-20.84 13.70,-20.38 13.71,-19.91 13.72,-19.77 13.74,-19.31 13.78,-18.88 13.83,-18.46 13.89,-18.03 13.96,-17.61 14.04,-17.19 14.10,-16.93"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="5.54,2.77 3.53,3.26 1.45,3.28 -0.57,2.83 -2.45,1.95 -4.08,0.67 -5.39,-0.94 -6.31,-2.80">
        <lane id="ring0_1_0" index="0" speed="8.33" length="3.16" width="4.00" shape="0.12,2.98 -0.57,2.83 -2.45,1.95 -2.75,1.71"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="-6.31,-2.80 -6.78,-4.81 -6.80,-6.88 -6.36,-8.90 -5.48,-10.77 -4.20,-12.40 -2.60,-13.71 -0.74,-14.62">
        <lane id="ring1_2_0" index="0" speed="8.33" length="2.95" width="4.00" shape="-6.39,-8.77 -6.36,-8.90 -5.48,-10.77 -5.02,-11.36"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-0.74,-14.62 1.27,-15.11 3.34,-15.13 5.36,-14.69 7.23,-13.81 8.87,-12.54 10.18,-10.94 11.09,-9.08">
        <lane id="ring2_3_0" index="0" speed="8.33" length="3.44" width="4.00" shape="4.44,-14.89 5.36,-14.69 7.23,-13.81 7.57,-13.55"/>
    </edge>
    <edge id="ring3_0" from="ring3" to="ring0" priority="3" spreadType="center" shape="11.09,-9.08 11.58,-7.07 11.60,-4.99 11.16,-2.97 10.28,-1.09 9.01,0.55 7.40,1.86 5.54,2.77">
        <lane id="ring3_0_0" index="0" speed="8.33" length="2.71" width="4.00" shape="11.11,-2.87 10.28,-1.09 9.82,-0.50"/>
    </edge>

    <junction id="j0" type="priority" x="14.96" y="-33.04" incLanes="e15r_0" intLanes=":j0_0_0" shape="18.74,-31.74 15.01,-33.18 14.91,-32.90 18.64,-31.46">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="-8.07" y="17.16" incLanes="e26r_0" intLanes=":j1_0_0" shape="-7.54,15.81 -11.30,14.47 -11.56,15.12 -7.85,16.62">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="dead_end" x="87.70" y="34.69" z="0.10" incLanes="e25_0" intLanes="" shape="87.70,34.69,0.10 89.05,31.46,0.10 87.70,34.69,0.10"/>
    <junction id="j11" type="dead_end" x="41.48" y="-95.76" incLanes="e16_0" intLanes="" shape="41.48,-95.76 38.39,-97.41 41.48,-95.76"/>
    <junction id="j12" type="dead_end" x="-91.57" y="-43.18" z="0.07" incLanes="e18_0" intLanes="" shape="-91.57,-43.18,0.07 -92.81,-39.91,0.07 -91.57,-43.18,0.07"/>
    <junction id="j13" type="priority" x="50.13" y="16.92" z="0.10" incLanes="e25r_0 e17_0" intLanes=":j13_0_0 :j13_1_0" shape="68.76,30.02,0.10 71.78,23.70,0.10 32.02,3.62,0.10 28.70,12.06,0.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="-14.98" y="38.90" incLanes="e6_0 e7r_0" intLanes=":j14_0_0 :j14_1_0" shape="-3.93,24.60 -13.80,21.00 -25.54,54.06 -17.61,57.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="24.36" y="-58.50" incLanes="e16r_0 e14_0" intLanes=":j15_0_0 :j15_1_0" shape="37.25,-78.52 30.79,-81.24 10.93,-39.29 20.27,-35.68">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j16" type="priority" x="-46.57" y="-25.41" z="0.07" incLanes="e19_0 e18r_0" intLanes=":j16_0_0 :j16_1_0" shape="-25.39,-12.01,0.07 -22.12,-20.97,0.07 -68.57,-38.24,0.07 -71.05,-31.70,0.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="-5.93" y="18.00" incLanes="e29r_0" intLanes=":j2_0_0" shape="-0.64,17.89 -5.01,15.94 -6.23,18.69 -2.12,20.50 -1.60,19.52 -1.16,18.87 -0.92,18.47">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j3" type="dead_end" x="-25.94" y="66.31" incLanes="e7_0" intLanes="" shape="-25.94,66.31 -21.72,67.88 -25.94,66.31"/>
    <junction id="j4" type="priority" x="13.15" y="-28.38" incLanes="e3r_0" intLanes=":j4_0_0" shape="17.14,-27.59 13.44,-29.10 12.37,-26.29 16.19,-24.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="10.75" y="-29.57" incLanes="e13r_0" intLanes=":j5_0_0" shape="11.06,-30.26 7.41,-31.90 6.89,-30.94 6.67,-30.62 6.44,-30.31 6.19,-29.92 5.88,-29.32 9.82,-27.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="25.70" y="4.17" z="0.10" incLanes="e1_0" intLanes=":j6_0_0" shape="25.75,4.19,0.10 27.22,1.02,0.10 27.03,0.93,0.10 25.47,4.06,0.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-21.29" y="-14.51" z="0.07" incLanes="e11_0" intLanes=":j7_0_0" shape="-21.08,-9.91,0.07 -19.21,-13.45,0.07 -21.89,-14.79,0.07 -23.60,-11.16,0.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-20.36" y="-16.59" z="0.07" incLanes="e10r_0" intLanes=":j8_0_0" shape="-18.23,-15.89,0.07 -17.19,-19.23,0.07 -19.85,-20.14,0.07 -21.06,-16.84,0.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="24.61" y="6.53" z="0.10" incLanes="e2r_0" intLanes=":j9_0_0" shape="23.70,9.99,0.10 25.27,6.84,0.10 22.56,5.60,0.10 21.14,8.81,0.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="5.54" y="2.77" incLanes="e24r_0 ring3_0_0" intLanes=":ring0_0_0 :ring0_1_0 :ring0_2_0" shape="13.72,7.76 16.04,4.26 14.01,3.98 12.44,3.63 11.34,3.20 10.71,2.69 10.54,2.10 10.85,1.44 8.74,-2.51 7.69,-0.72 6.45,0.58 5.03,1.37 3.42,1.66 1.63,1.45 -0.34,0.73 0.55,5.13 2.80,5.87 3.34,6.29 3.49,6.74 3.25,7.22 2.67,7.70 6.97,10.80 9.40,9.32 10.24,8.75 11.12,8.29 12.24,7.96">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="-6.31" y="-2.80" incLanes="ring0_1_0 e4r_0" intLanes=":ring1_0_0 :ring1_1_0 :ring1_2_0" shape="-4.65,2.76 -0.68,0.57 -2.58,-0.55 -3.94,-1.87 -4.76,-3.39 -5.05,-5.12 -4.80,-7.06 -4.01,-9.20 -8.52,-8.38 -9.33,-5.17 -9.69,-4.19 -10.01,-3.63 -10.30,-3.49 -10.57,-3.78 -8.01,2.21 -8.09,1.00 -7.68,0.91 -6.97,1.18 -5.96,1.80">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-0.74" y="-14.62" incLanes="e21r_0 ring1_2_0" intLanes=":ring2_0_0 :ring2_1_0 :ring2_2_0" shape="4.90,-12.70 3.98,-17.04 1.77,-17.80 1.31,-18.26 1.26,-18.77 1.65,-19.33 2.47,-19.95 -1.73,-22.59 -4.24,-21.25 -5.10,-20.73 -5.98,-20.27 -7.09,-19.83 -8.65,-19.39 -10.47,-15.49 -8.47,-15.64 -6.98,-15.58 -5.99,-15.32 -5.50,-14.85 -5.52,-14.17 -6.05,-13.28 -3.94,-9.34 -2.89,-11.14 -1.67,-12.45 -0.28,-13.26 1.27,-13.57 3.00,-13.38">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="11.09" y="-9.08" incLanes="e8r_0 ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0 :ring3_2_0" shape="8.70,-2.43 13.27,-3.26 14.35,-5.64 15.10,-5.89 16.00,-5.53 17.04,-4.54 18.20,-2.99 20.01,-6.87 18.82,-9.45 18.51,-10.41 18.21,-11.37 17.82,-12.52 17.17,-14.06 11.72,-19.14 11.60,-15.76 11.30,-14.76 10.85,-14.24 10.24,-14.18 9.48,-14.60 5.49,-12.42 7.38,-11.29 8.72,-9.96 9.52,-8.40 9.79,-6.63 9.51,-4.63">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>

    <connection from="e1" to="e17" fromLane="0" toLane="0" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e10r" to="e21r" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e11" to="e19" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e13r" to="e14" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e14" to="e16" fromLane="0" toLane="0" shape="12.80,-38.57 13.82,-40.70 14.48,-42.06 14.92,-42.97 15.80,-44.77 16.69,-46.57 17.59,-48.36 18.04,-49.26 19.90,-52.93 20.34,-53.82 20.79,-54.71 21.01,-55.15 21.44,-56.04 21.88,-56.93 22.31,-57.83 22.52,-58.27 22.95,-59.17 23.15,-59.62 23.57,-60.52 23.99,-61.42 24.19,-61.87 24.61,-62.77 25.01,-63.68 25.41,-64.58 25.81,-65.49 26.01,-65.95 26.40,-66.86 26.79,-67.77 27.18,-68.68 30.56,-76.78 31.37,-78.71 32.41,-80.56" via=":j15_1_0" dir="s" state="M"/>
    <connection from="e15r" to="e3r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e15r" fromLane="0" toLane="0" shape="35.63,-79.20 35.06,-77.17 34.25,-75.23 27.20,-58.35 26.82,-57.43 26.06,-55.59 25.68,-54.67 24.94,-52.82 20.93,-42.85 20.38,-41.47 19.65,-39.61 19.11,-38.22 18.41,-36.40" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e17" to="e25" fromLane="0" toLane="0" shape="31.37,5.26 33.91,6.71 34.77,7.19 35.20,7.43 36.07,7.92 36.50,8.15 37.38,8.63 38.25,9.10 38.68,9.33 39.56,9.79 40.44,10.25 41.32,10.71 42.21,11.16 42.65,11.38 43.53,11.83 44.42,12.27 67.26,23.45 69.15,24.37 70.13,24.85 71.02,25.28" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e18r" to="e10r" fromLane="0" toLane="0" shape="-69.19,-36.61 -67.14,-36.10 -65.18,-35.35 -56.06,-31.88 -54.66,-31.35 -32.41,-22.91 -31.02,-22.39 -22.72,-19.32" via=":j16_1_0" dir="s" state="M"/>
    <connection from="e19" to="e18" fromLane="0" toLane="0" shape="-24.70,-13.90 -26.33,-14.66 -27.69,-15.29 -29.50,-16.12 -30.86,-16.73 -31.77,-17.14 -33.14,-17.74 -34.50,-18.34 -36.33,-19.14 -38.16,-19.93 -39.54,-20.51 -41.37,-21.28 -42.29,-21.67 -48.07,-24.06 -48.99,-24.44 -49.91,-24.82 -51.29,-25.38 -52.21,-25.76 -53.60,-26.32 -54.52,-26.68 -56.37,-27.42 -57.76,-27.97 -59.62,-28.69 -60.55,-29.05 -61.47,-29.41 -63.34,-30.12 -64.73,-30.65 -65.66,-31.00 -66.68,-31.38 -68.64,-32.12 -70.43,-33.33" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e21r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="R" state="m" visibility="9.00"/>
    <connection from="e24r" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="R" state="m" visibility="9.00"/>
    <connection from="e25r" to="e2r" fromLane="0" toLane="0" shape="69.52,28.44 68.50,28.22 67.50,27.74 65.62,26.81 55.75,21.94 54.86,21.50 53.97,21.06 53.08,20.63 52.19,20.20 50.84,19.56 49.49,18.93 48.59,18.51 47.69,18.10 46.78,17.68 45.88,17.28 44.97,16.87 43.60,16.27 42.70,15.87 41.78,15.48 40.87,15.09 39.50,14.51 38.58,14.13 37.66,13.75 36.28,13.19 29.35,10.42" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e26r" to="e4r" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e29r" to="e6" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e24r" fromLane="0" toLane="0" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e3r" to="e8r" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e4r" to="ring1_2" fromLane="0" toLane="0" via=":ring1_2_0" dir="R" state="m" visibility="9.00"/>
    <connection from="e6" to="e7" fromLane="0" toLane="0" shape="-6.04,23.83 -8.26,28.83 -8.66,29.74 -9.45,31.57 -9.85,32.48 -10.63,34.31 -11.22,35.68 -14.42,43.28 -14.80,44.20 -15.38,45.58 -15.76,46.50 -16.13,47.42 -16.70,48.80 -17.44,50.65 -18.13,52.36 -18.91,54.31 -19.13,54.86 -19.71,56.31" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e7r" to="e26r" fromLane="0" toLane="0" shape="-23.68,54.78 -22.86,52.73 -22.49,51.81 -22.09,50.79 -21.94,50.42 -21.40,49.03 -21.05,48.10 -20.70,47.17 -20.35,46.25 -19.83,44.84 -19.49,43.91 -18.99,42.51 -18.49,41.11 -18.17,40.17 -17.68,38.76 -17.36,37.82 -16.89,36.41 -16.58,35.47 -14.54,29.20 -14.22,28.24 -14.06,27.76 -13.74,26.81 -13.41,25.85 -13.25,25.37 -12.91,24.42 -12.57,23.47 -12.23,22.52 -11.92,21.68" via=":j14_1_0" dir="s" state="M"/>
    <connection from="e8r" to="ring3_0" fromLane="0" toLane="0" via=":ring3_0_0" dir="R" state="m" visibility="9.00"/>
    <connection from="ring0_1" to="e11" fromLane="0" toLane="0" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="e13r" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_2_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e1" fromLane="0" toLane="0" via=":ring3_1_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_0" fromLane="0" toLane="0" via=":ring3_2_0" dir="s" state="M"/>
    <connection from="ring3_0" to="e29r" fromLane="0" toLane="0" via=":ring0_1_0" dir="r" state="M"/>
    <connection from="ring3_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_2_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e3r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_0" to="e4r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_1" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_1" to="e26r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_1" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_1" to="e10r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e21r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e24r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring0_1" to="e29r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_2" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_2" to="ring1_2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring2_1" to="e13r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring2_2" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring3_0" to="ring3_0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring3_1" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_2" to="ring3_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3" edges="ring0_1 ring1_2 ring2_3 ring3_0"/>

</net>
