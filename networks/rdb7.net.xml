<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:36.421232+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb7/rdb7.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb7/rdb7.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb7/rdb7.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb7.net.xml.8j7oojem.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.21" width="4.00" shape="-3.62,25.91,0.15 -3.60,25.76"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.94" width="4.51" shape="-23.00,10.61 -25.87,11.25,0.14"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="82.52,-21.26,0.14 82.23,-21.18,0.14"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="81.26,-24.54,0.14 81.55,-24.62,0.14"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.41" width="4.07" shape="60.39,-14.56 58.47,-13.68 50.39,-11.10 49.45,-10.80 48.50,-10.49 46.60,-9.87 45.66,-9.56 43.77,-8.93 42.36,-8.45 39.88,-7.61 39.40,-7.45 38.45,-7.13 37.96,-6.97 37.00,-6.66 36.04,-6.36 35.55,-6.21 34.59,-5.91 34.10,-5.76 33.52,-5.59 33.04,-5.44 32.58,-5.29 31.56,-4.95"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.91" width="3.50" shape="29.39,-11.74 29.09,-13.85 29.56,-13.95 30.01,-14.06 30.47,-14.17 31.93,-10.79 32.59,-10.46 33.08,-10.59 33.56,-10.72 34.05,-10.84 34.53,-10.95 35.02,-11.06 35.51,-11.17 36.00,-11.27 36.49,-11.37 36.98,-11.46 37.47,-11.55 37.97,-11.63 38.46,-11.70 38.96,-11.77 44.72,-12.58 45.21,-12.65 45.71,-12.72 46.20,-12.80 46.69,-12.88 47.19,-12.97 47.68,-13.05 48.17,-13.14 48.66,-13.24 49.15,-13.33 49.64,-13.43 50.13,-13.54 50.62,-13.64 51.11,-13.75 51.60,-13.86 52.08,-13.98 52.57,-14.10 53.05,-14.22 53.54,-14.34 54.02,-14.47 54.50,-14.60 54.99,-14.73 55.47,-14.87 55.95,-15.00 56.43,-15.15 56.91,-15.29 57.38,-15.44 56.60,-19.53 58.46,-20.62 58.55,-20.33"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.58" width="4.00" shape="3.36,29.67 3.18,30.58 3.02,31.56 2.94,32.05 2.83,32.73 2.67,33.73 2.50,34.72 2.33,35.72 2.15,36.72 1.96,37.71 1.77,38.71 0.01,47.57 -0.18,48.55 -0.47,50.02 -0.84,51.97 -1.03,52.95 -3.71,67.49 -4.09,69.56"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="42.67" width="4.00" shape="-7.83,68.87 -7.50,66.80 -6.92,66.40 -5.26,66.19 -5.08,65.20 -4.92,64.22 -4.75,63.23 -4.60,62.24 -4.52,61.74 -4.37,60.75 -4.23,59.76 -4.09,58.77 -4.03,58.27 -3.90,57.28 -3.77,56.29 -3.65,55.29 -3.54,54.30 -3.43,53.30 -3.38,52.80 -3.28,51.81 -3.19,50.81 -3.10,49.81 -2.83,46.65 -2.75,45.65 -2.63,44.15 -2.55,43.16 -2.40,41.16 -2.26,39.16 -2.16,37.67 -2.03,35.67 -1.97,34.67 -1.78,31.45 -1.69,29.99 -1.65,29.36 -2.81,29.28"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" width="4.63" shape="-29.74,12.16 -39.28,14.43 -40.25,14.66 -41.70,15.01 -47.07,16.34 -53.24,17.86 -53.70,17.97 -54.16,18.09 -54.62,18.22 -55.08,18.35 -55.53,18.49 -55.99,18.63 -56.45,18.77 -57.01,18.96 -58.42,19.42"/>
    </edge>
    <edge id=":j15_1" function="internal">
        <lane id=":j15_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.47" width="3.72" shape="-59.70,15.56 -58.35,14.86 -57.78,14.67 -55.58,14.49 -53.61,15.67 -51.71,15.04 -50.29,14.56 -48.87,14.08 -47.92,13.75 -47.74,13.69 -46.50,13.26 -45.56,12.93 -44.62,12.60 -43.20,12.10 -37.71,10.15 -36.77,9.81 -35.35,9.32 -34.41,8.99 -32.52,8.34 -31.20,7.89 -31.88,5.89,0.14"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="38.18" width="3.50" shape="10.95,-73.15 10.78,-71.06 9.97,-67.17 8.36,-65.80 8.28,-64.80 8.21,-63.80 8.07,-61.80 7.97,-60.31 7.87,-58.81 7.75,-56.81 7.66,-55.31 7.64,-54.86 6.87,-40.83 6.82,-39.83 6.77,-38.83 6.72,-37.83 6.68,-36.83 6.65,-36.10 6.90,-36.09"/>
    </edge>
    <edge id=":j16_1" function="internal">
        <lane id=":j16_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.55" width="3.50" shape="2.22,-36.27 2.41,-37.41 2.56,-38.40 2.64,-38.91 3.04,-41.30 3.36,-43.20 3.69,-45.10 4.01,-46.99 4.33,-48.89 4.66,-50.78 4.89,-52.12 5.05,-53.10 5.29,-54.58 5.38,-55.15 5.44,-55.55 5.59,-56.54 5.74,-57.52 5.88,-58.50 6.08,-59.98 6.21,-60.97 6.34,-61.95 6.52,-63.43 6.69,-64.91 6.79,-65.90 6.95,-67.38 7.04,-68.37 7.13,-69.36 7.26,-70.85 7.30,-71.34 7.47,-73.43"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.16" shape="30.60,-4.64,0.14 27.77,-3.66"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.98" width="3.70" shape="-27.66,4.47,0.14 -24.85,3.50"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.74" width="4.17" shape="4.26,24.91 3.56,28.58,0.15"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.26" width="5.07" shape="8.16,-26.30,0.04 8.15,-25.04,0.03 8.31,-24.18,0.02 8.48,-23.32,0.01 8.47,-22.07"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="8.49,-31.83,0.14 8.48,-31.54,0.14"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.02" width="4.34" shape="1.14,-29.74 1.28,-30.62 1.46,-31.21 1.64,-31.80 1.78,-32.69"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.63" length="9.86" width="4.00" shape="24.15,-1.84 21.62,-0.50 20.10,0.84 19.07,2.63 17.99,5.32"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="11.06" width="4.00" shape="18.32,-5.46 19.05,-2.39 19.30,-0.00 18.98,2.35 17.99,5.32"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.99" width="4.22" shape="11.62,13.38 9.23,15.09 7.76,16.53 6.73,18.31 5.69,21.06"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="10.87" width="4.00" shape="11.62,13.38 8.98,15.04 6.84,15.92 4.54,16.24 1.43,16.17"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="9.99" width="4.00" shape="1.07,16.15 -1.84,15.87 -3.79,15.32 -5.60,14.30 -8.06,12.65"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.88" length="9.05" width="4.00" shape="-4.03,20.52 -4.70,17.80 -5.59,15.58 -6.71,13.87 -8.06,12.65"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.72" length="3.21" width="4.50" shape="-8.23,12.54 -10.20,15.07"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="6.31" width="4.16" shape="-8.23,12.54 -9.43,11.67 -10.14,10.92 -10.72,10.06 -11.56,8.80"/>
        <lane id=":ring3_1_1" index="1" speed="8.33" length="6.31" width="4.16" shape="-8.23,12.54 -9.30,11.06 -8.93,9.47 -8.33,7.65 -8.69,5.52"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.64" width="4.16" shape="-19.51,0.78 -17.11,-0.72 -15.61,-2.02 -14.52,-3.68 -13.39,-6.28"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="10.44" width="4.16" shape="-13.76,4.10 -14.49,1.03 -14.76,-1.18 -14.44,-3.33 -13.39,-6.28"/>
        <lane id=":ring4_1_1" index="1" speed="8.33" length="10.44" width="4.16" shape="-9.36,4.09 -10.32,1.27 -10.59,-0.81 -10.19,-2.89 -9.13,-5.68"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.50" width="5.04" shape="-6.66,-14.62 -4.07,-16.33 -2.42,-17.77 -1.22,-19.56 0.02,-22.34"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="16.03" width="4.00" shape="-5.30,-10.51 -0.64,-13.96 3.28,-16.05 6.46,-16.78 8.91,-16.15"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="12.48" width="4.00" shape="11.93,-20.83 12.71,-17.57 13.69,-14.87 14.96,-12.27 16.57,-9.32"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.27" width="4.20" shape="9.08,-16.04 11.00,-15.48 12.57,-15.93 14.14,-16.39 16.06,-15.83"/>
    </edge>
    <edge id=":ring6_2" function="internal">
        <lane id=":ring6_2_0" index="0" speed="8.33" length="10.27" width="4.00" shape="9.08,-16.04 11.69,-14.47 13.50,-13.32 14.98,-11.84 16.57,-9.32"/>
    </edge>

    <edge id="e10r" from="j7" to="j6" priority="1" shape="6.74,-31.75,0.14 6.72,-31.25,0.14 6.70,-30.75,0.14 6.68,-30.25,0.14 6.65,-29.75,0.14 6.62,-29.25,0.14 6.59,-28.76,0.13 6.56,-28.26,0.10 6.53,-27.76,0.08 6.49,-27.25,0.06 6.45,-26.76,0.04 6.14,-23.77">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.25" width="3.50" shape="8.48,-31.54,0.14 8.47,-31.18,0.14 8.45,-30.68,0.14 8.43,-30.16,0.14 8.40,-29.65,0.14 8.37,-29.14,0.14 8.34,-28.65,0.13 8.31,-28.16,0.10 8.28,-27.64,0.08 8.23,-27.11,0.06 8.19,-26.58,0.04 8.16,-26.30,0.04"/>
    </edge>
    <edge id="e11r" from="ring5" to="j8" priority="1" spreadType="center" shape="-1.84,-16.74 -2.02,-18.77 -1.76,-19.13 -1.45,-19.56 -1.22,-19.90 -1.00,-20.26 -0.79,-20.62 -0.59,-20.99 -0.41,-21.37 -0.23,-21.75 -0.06,-22.14 0.10,-22.53 0.24,-22.93 0.38,-23.35 0.45,-23.57 0.54,-24.04 0.61,-24.48 0.67,-24.91 0.69,-25.15 1.21,-30.48">
        <lane id="e11r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.52" width="5.04" shape="0.02,-22.34 0.10,-22.53 0.24,-22.93 0.38,-23.35 0.45,-23.57 0.54,-24.04 0.61,-24.48 0.67,-24.91 0.69,-25.15 1.14,-29.74"/>
    </edge>
    <edge id="e12" from="ring6" to="j13" priority="1" spreadType="center" shape="12.21,-14.05 14.81,-16.03 15.38,-16.30 15.59,-16.15 15.81,-16.00 16.02,-15.85 16.24,-15.71 16.47,-15.57 16.69,-15.43 16.93,-15.29 17.16,-15.16 17.40,-15.03 17.65,-14.91 17.90,-14.79 18.16,-14.68 18.42,-14.57 18.69,-14.47 18.96,-14.37 19.24,-14.29 19.52,-14.21 19.81,-14.14 20.10,-14.08 20.44,-14.03 20.57,-14.00 21.23,-13.97 21.69,-13.96 22.15,-13.94 22.58,-13.94 23.02,-10.52 23.37,-10.57 23.86,-10.64 24.32,-10.71 24.79,-10.79 25.27,-10.88 25.76,-10.97 26.23,-11.05 26.70,-11.15 27.17,-11.25 27.64,-11.35 28.13,-11.46 28.59,-11.57 29.06,-11.68 29.26,-11.73">
        <lane id="e12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.86" width="4.20" shape="16.06,-15.83 16.24,-15.71 16.47,-15.57 16.69,-15.43 16.93,-15.29 17.16,-15.16 17.40,-15.03 17.65,-14.91 17.90,-14.79 18.16,-14.68 18.42,-14.57 18.69,-14.47 18.96,-14.37 19.24,-14.29 19.52,-14.21 19.81,-14.14 20.10,-14.08 20.44,-14.03 20.57,-14.00 21.23,-13.97 21.69,-13.96 22.15,-13.94 22.58,-13.94 23.02,-10.52 23.37,-10.57 23.86,-10.64 24.32,-10.71 24.79,-10.79 25.27,-10.88 25.76,-10.97 26.23,-11.05 26.70,-11.15 27.17,-11.25 27.64,-11.35 28.13,-11.46 28.59,-11.57 29.06,-11.68 29.39,-11.76"/>
    </edge>
    <edge id="e15r" from="j15" to="j3" priority="1" shape="-31.28,7.65,0.14 -30.34,7.33,0.14 -26.35,5.99,0.14">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.45" width="3.72" shape="-31.88,5.89,0.14 -30.93,5.57,0.14 -27.66,4.47,0.14"/>
    </edge>
    <edge id="e16" from="j14" to="j9" priority="1" shape="-6.06,69.20,0.15 -7.01,74.36,0.15 -7.18,75.35,0.15 -7.36,76.33,0.15 -7.53,77.32,0.15 -7.70,78.30,0.15 -7.86,79.29,0.15 -8.03,80.28,0.15 -8.19,81.26,0.15 -8.34,82.25,0.15 -8.49,83.24,0.15 -8.64,84.23,0.15 -8.79,85.22,0.15 -8.94,86.21,0.15 -9.08,87.20,0.15 -9.98,93.72,0.15 -10.12,94.71,0.15 -72.75,531.77,0.15">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.28" width="4.00" shape="-4.09,69.56,0.15 -5.04,74.72,0.15 -5.21,75.70,0.15 -5.39,76.68,0.15 -5.56,77.66,0.15 -5.73,78.63,0.15 -5.89,79.62,0.15 -6.06,80.61,0.15 -6.21,81.57,0.15 -6.36,82.55,0.15 -6.51,83.54,0.15 -6.66,84.53,0.15 -6.81,85.52,0.15 -6.96,86.50,0.15 -7.10,87.47,0.15 -8.00,93.99,0.15 -8.14,94.99,0.15 -70.77,532.05,0.15"/>
    </edge>
    <edge id="e16r" from="j9" to="j14" priority="1" shape="-72.75,531.77,0.15 -10.12,94.71,0.15 -9.98,93.72,0.15 -9.08,87.20,0.15 -8.94,86.21,0.15 -8.79,85.22,0.15 -8.64,84.23,0.15 -8.49,83.24,0.15 -8.34,82.25,0.15 -8.19,81.26,0.15 -8.03,80.28,0.15 -7.86,79.29,0.15 -7.70,78.30,0.15 -7.53,77.32,0.15 -7.36,76.33,0.15 -7.18,75.35,0.15 -7.01,74.36,0.15 -6.06,69.20,0.15">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.43" width="3.59" shape="-74.53,531.52,0.15 -11.90,94.46,0.15 -11.76,93.47,0.15 -10.86,86.95,0.15 -10.72,85.95,0.15 -10.56,84.95,0.15 -10.41,83.96,0.15 -10.26,82.97,0.15 -10.11,81.98,0.15 -9.96,80.98,0.15 -9.80,79.98,0.15 -9.63,78.99,0.15 -9.47,78.00,0.15 -9.30,77.01,0.15 -9.13,76.02,0.15 -8.95,75.04,0.15 -8.78,74.04,0.15 -7.83,68.87,0.15"/>
    </edge>
    <edge id="e17" from="j13" to="j11" priority="1" shape="59.86,-16.23,0.14 61.93,-16.89,0.14 63.84,-17.49,0.14 64.79,-17.78,0.14 66.23,-18.23,0.14 72.98,-20.28,0.14 74.89,-20.86,0.14 75.85,-21.14,0.14 77.77,-21.71,0.14 78.73,-21.99,0.14 81.89,-22.90,0.14">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.92" width="3.50" shape="59.33,-17.90,0.14 61.40,-18.56,0.14 63.32,-19.16,0.14 64.27,-19.45,0.14 65.72,-19.90,0.14 72.47,-21.95,0.14 74.39,-22.54,0.14 75.35,-22.82,0.14 77.27,-23.39,0.14 78.24,-23.67,0.14 81.26,-24.54,0.14"/>
    </edge>
    <edge id="e17r" from="j11" to="j13" priority="1" shape="81.89,-22.90,0.14 78.73,-21.99,0.14 77.77,-21.71,0.14 75.85,-21.14,0.14 74.89,-20.86,0.14 72.98,-20.28,0.14 66.23,-18.23,0.14 64.79,-17.78,0.14 63.84,-17.49,0.14 61.93,-16.89,0.14 59.86,-16.23,0.14">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.82" width="3.50" shape="82.23,-21.18,0.14 79.22,-20.31,0.14 78.27,-20.03,0.14 76.35,-19.46,0.14 75.39,-19.18,0.14 73.49,-18.61,0.14 66.74,-16.56,0.14 65.31,-16.11,0.14 64.36,-15.82,0.14 62.46,-15.22,0.14 60.39,-14.56,0.14"/>
    </edge>
    <edge id="e18_0" from="j5" to="j14" priority="1" shape="1.37,28.95,0.15 1.24,29.66,0.15">
        <lane id="e18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.11" width="4.17" shape="3.56,28.58,0.15 3.36,29.67,0.15"/>
    </edge>
    <edge id="e18_1" from="ring1" to="j5" priority="1" spreadType="center" shape="7.18,15.51 7.48,17.63 7.25,17.97 7.02,18.32 6.81,18.67 6.61,19.03 6.41,19.40 6.23,19.77 6.05,20.15 5.89,20.54 5.74,20.93 5.61,21.30 5.42,21.89 5.13,22.84 4.69,22.81 4.51,23.70 4.31,24.67 4.26,24.91">
        <lane id="e18_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.45" width="4.22" shape="5.69,21.06 5.61,21.30 5.42,21.89 5.13,22.84 4.69,22.81 4.51,23.70 4.31,24.67 4.26,24.91"/>
    </edge>
    <edge id="e20" from="j6" to="ring6" priority="1" spreadType="center" shape="8.47,-22.06 8.46,-21.96 11.70,-22.06 11.97,-20.62 12.07,-20.40 12.18,-20.19 12.28,-20.00 12.38,-19.82 12.48,-19.65 12.58,-19.49 12.67,-19.33 12.76,-19.18 12.85,-19.03 12.93,-18.88 13.02,-18.73 13.09,-18.62 13.18,-18.47 13.26,-18.33 13.35,-18.20 13.44,-18.06 13.53,-17.93 13.63,-17.80 13.73,-17.67 13.83,-17.54 13.94,-17.41 13.48,-16.39 12.21,-14.05">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.60" width="5.07" shape="8.47,-22.07 8.46,-21.96 11.70,-22.06 11.93,-20.83"/>
    </edge>
    <edge id="e21r" from="j14" to="j0" priority="1" shape="-1.90,29.34,0.15 -1.84,28.39,0.15 -1.80,27.89,0.15 -1.76,27.39,0.15 -1.71,26.89,0.15 -1.63,26.11,0.15">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.32" width="4.00" shape="-3.90,29.21,0.15 -3.84,28.25,0.15 -3.79,27.73,0.15 -3.75,27.21,0.15 -3.70,26.69,0.15 -3.62,25.91,0.15"/>
    </edge>
    <edge id="e22" from="j16" to="j7" priority="1" shape="6.90,-36.09,0.14 6.79,-33.19,0.14 6.74,-31.75,0.14">
        <lane id="e22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.19" width="3.50" shape="8.65,-36.02,0.14 8.54,-33.13,0.14 8.49,-31.83,0.14"/>
    </edge>
    <edge id="e24" from="j8" to="j16" priority="1" shape="3.86,-31.72 3.94,-32.48 3.99,-32.98 4.05,-33.47 4.11,-33.97 4.28,-35.29 4.41,-36.28">
        <lane id="e24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.61" width="4.34" shape="1.78,-32.69 1.83,-33.22 1.90,-33.73 1.96,-34.24 2.13,-35.57 2.22,-36.27"/>
    </edge>
    <edge id="e25" from="ring3" to="j1" priority="1" spreadType="center" shape="-7.73,12.87 -9.74,14.66 -10.78,15.59 -10.95,15.46 -11.13,15.33 -11.31,15.19 -11.49,15.06 -11.67,14.93 -11.86,14.80 -12.06,14.67 -12.26,14.55 -12.46,14.42 -12.67,14.30 -12.88,14.18 -13.11,14.06 -13.34,13.95 -13.57,13.85 -13.81,13.75 -14.06,13.66 -14.32,13.58 -14.58,13.50 -14.88,13.44 -15.62,13.38 -16.08,13.35 -16.56,13.32 -17.03,13.29 -17.50,13.27 -17.99,13.26 -18.51,9.80 -18.97,9.88 -19.46,9.95 -19.93,10.04 -20.42,10.12 -20.89,10.20 -21.39,10.29 -21.85,10.38 -22.34,10.48 -22.81,10.56 -23.28,10.67 -23.69,10.75">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.63" width="4.50" shape="-10.20,15.07 -10.78,15.59 -10.95,15.46 -11.13,15.33 -11.31,15.19 -11.49,15.06 -11.67,14.93 -11.86,14.80 -12.06,14.67 -12.26,14.55 -12.46,14.42 -12.67,14.30 -12.88,14.18 -13.11,14.06 -13.34,13.95 -13.57,13.85 -13.81,13.75 -14.06,13.66 -14.32,13.58 -14.58,13.50 -14.88,13.44 -15.62,13.38 -16.08,13.35 -16.56,13.32 -17.03,13.29 -17.50,13.27 -17.99,13.26 -18.51,9.80 -18.97,9.88 -19.46,9.95 -19.93,10.04 -20.42,10.12 -20.89,10.20 -21.39,10.29 -21.85,10.38 -22.34,10.48 -22.81,10.56 -23.00,10.61"/>
    </edge>
    <edge id="e27" from="j10" to="j11" priority="1" shape="486.54,-134.56,0.14 116.19,-32.64,0.14 115.22,-32.37,0.14 113.78,-31.97,0.14 93.73,-26.31,0.14 92.76,-26.04,0.14 91.80,-25.76,0.14 81.89,-22.90,0.14">
        <lane id="e27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.60" width="3.50" shape="487.00,-132.87,0.14 116.65,-30.95,0.14 115.69,-30.68,0.14 114.25,-30.29,0.14 94.21,-24.63,0.14 93.24,-24.36,0.14 92.29,-24.08,0.14 82.52,-21.26,0.14"/>
    </edge>
    <edge id="e27r" from="j11" to="j10" priority="1" shape="81.89,-22.90,0.14 91.80,-25.76,0.14 92.76,-26.04,0.14 93.73,-26.31,0.14 113.78,-31.97,0.14 115.22,-32.37,0.14 116.19,-32.64,0.14 486.54,-134.56,0.14">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.65" width="3.50" shape="81.55,-24.62,0.14 91.31,-27.44,0.14 92.28,-27.72,0.14 93.25,-27.99,0.14 113.31,-33.65,0.14 114.75,-34.06,0.14 115.72,-34.33,0.14 486.08,-136.25,0.14"/>
    </edge>
    <edge id="e28" from="j15" to="j12" priority="1" shape="-59.15,17.22,0.14 -60.05,17.52,0.14 -61.00,17.84,0.14 -61.95,18.16,0.14 -62.89,18.48,0.14 -63.84,18.81,0.14 -65.26,19.30,0.14 -66.20,19.64,0.14 -67.61,20.14,0.14 -69.02,20.65,0.14 -69.96,20.99,0.14 -70.90,21.34,0.14 -71.84,21.68,0.14 -73.24,22.21,0.14">
        <lane id="e28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.86" width="4.63" shape="-58.42,19.42,0.14 -59.31,19.72,0.14 -60.26,20.03,0.14 -61.21,20.35,0.14 -62.14,20.67,0.14 -63.08,21.00,0.14 -64.49,21.48,0.14 -65.42,21.82,0.14 -66.83,22.32,0.14 -68.23,22.83,0.14 -69.16,23.16,0.14 -70.10,23.51,0.14 -71.03,23.85,0.14 -72.42,24.38,0.14"/>
    </edge>
    <edge id="e28r" from="j12" to="j15" priority="1" shape="-73.24,22.21,0.14 -71.84,21.68,0.14 -70.90,21.34,0.14 -69.96,20.99,0.14 -69.02,20.65,0.14 -67.61,20.14,0.14 -66.20,19.64,0.14 -65.26,19.30,0.14 -63.84,18.81,0.14 -62.89,18.48,0.14 -61.95,18.16,0.14 -61.00,17.84,0.14 -60.05,17.52,0.14 -59.15,17.22,0.14">
        <lane id="e28r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.02" width="3.50" shape="-73.86,20.57,0.14 -72.45,20.04,0.14 -71.50,19.70,0.14 -70.56,19.35,0.14 -69.62,19.00,0.14 -68.20,18.49,0.14 -66.79,17.99,0.14 -65.84,17.65,0.14 -64.41,17.16,0.14 -63.46,16.83,0.14 -62.51,16.50,0.14 -61.56,16.18,0.14 -60.61,15.86,0.14 -59.70,15.56,0.14"/>
    </edge>
    <edge id="e3r" from="j0" to="ring2" priority="1" spreadType="center" shape="-3.60,25.76 -3.57,25.41 -3.52,24.93 -3.49,24.48 -3.46,23.98 -3.42,23.50 -3.40,23.02 -3.37,22.54 -3.75,22.10 -3.77,22.00 -3.84,21.51 -3.93,21.03 -4.02,20.55 -4.11,20.08 -4.21,19.60 -4.31,19.13 -4.41,18.66 -4.51,18.19 -4.61,17.71 -4.70,17.35 -4.80,17.03 -4.14,14.93">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.42" width="4.00" shape="-3.60,25.76 -3.57,25.41 -3.52,24.93 -3.49,24.48 -3.46,23.98 -3.42,23.50 -3.40,23.02 -3.37,22.54 -3.75,22.10 -3.77,22.00 -3.84,21.51 -3.93,21.03 -4.03,20.52"/>
    </edge>
    <edge id="e4" from="j1" to="j15" priority="1" shape="-25.70,8.90,0.14 -30.57,10.04,0.14">
        <lane id="e4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.98" width="4.51" shape="-25.87,11.25,0.14 -29.74,12.16,0.14"/>
    </edge>
    <edge id="e5r_0" from="j13" to="j2" priority="1" shape="30.94,-6.89,0.14 29.78,-6.52,0.14">
        <lane id="e5r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.01" width="4.07" shape="31.56,-4.95,0.14 30.60,-4.64,0.14"/>
    </edge>
    <edge id="e5r_1" from="j2" to="ring0" priority="1" spreadType="center" shape="27.97,-3.73 27.34,-3.52 26.87,-3.36 25.94,-3.03 25.42,-2.44 24.52,-2.01 24.07,-1.80 23.69,-1.60 23.34,-1.40 23.00,-1.18 22.67,-0.95 22.34,-0.72 22.03,-0.47 21.73,-0.21 21.45,0.06 21.17,0.33 19.05,0.51">
        <lane id="e5r_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.12" width="4.16" shape="27.77,-3.66 27.34,-3.52 26.87,-3.36 25.94,-3.03 25.42,-2.44 24.52,-2.01 24.15,-1.84"/>
    </edge>
    <edge id="e7r" from="j3" to="ring4" priority="1" spreadType="center" shape="-25.56,3.76 -25.31,3.67 -24.86,3.51 -24.40,3.33 -23.94,3.15 -23.48,2.97 -23.02,2.80 -22.59,2.62 -22.14,2.44 -21.68,2.24 -21.24,2.05 -20.88,1.56 -20.45,1.32 -20.03,1.08 -19.61,0.84 -19.19,0.59 -18.67,0.27 -18.31,0.03 -17.97,-0.21 -17.64,-0.46 -17.32,-0.72 -17.01,-1.00 -16.72,-1.28 -16.43,-1.57 -14.38,-1.74">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.07" width="3.70" shape="-24.85,3.50 -24.40,3.33 -23.94,3.15 -23.48,2.97 -23.02,2.80 -22.59,2.62 -22.14,2.44 -21.68,2.24 -21.24,2.05 -20.88,1.56 -20.45,1.32 -20.03,1.08 -19.61,0.84 -19.51,0.78"/>
    </edge>
    <edge id="e9" from="j16" to="j4" priority="1" shape="9.21,-73.29,0.14 9.32,-74.65,0.14 9.88,-81.78,0.14 54.91,-662.26,0.14">
        <lane id="e9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.73" width="3.50" shape="7.47,-73.43,0.14 7.58,-74.79,0.14 8.14,-81.92,0.14 53.17,-662.40,0.14"/>
    </edge>
    <edge id="e9r" from="j4" to="j16" priority="1" shape="54.91,-662.26,0.14 9.88,-81.78,0.14 9.32,-74.65,0.14 9.21,-73.29,0.14">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.75" width="3.50" shape="56.65,-662.12,0.14 11.62,-81.64,0.14 11.06,-74.51,0.14 10.95,-73.15,0.14"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="19.05,0.51 18.80,2.53 18.31,4.50 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 10.90,13.87 9.09,14.80 7.18,15.51">
        <lane id="ring0_1_0" index="0" speed="8.33" length="10.46" width="4.00" shape="17.99,5.32 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 11.62,13.38"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="7.18,15.51 4.93,16.03 2.62,16.23 0.31,16.11 -1.96,15.67 -4.14,14.93">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.35" width="4.00" shape="1.43,16.17 1.07,16.15"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-4.14,14.93 -6.00,14.01 -7.73,12.87">
        <lane id="ring2_3_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-8.06,12.65 -8.23,12.54"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-6.48,11.21 -7.87,10.02 -9.11,8.67 -10.16,7.17 -11.03,5.55 -11.68,3.84 -12.11,2.06 -12.32,0.24 -12.30,-1.59">
        <lane id="ring3_4_0" index="0" speed="8.33" length="3.40" width="4.16" shape="-11.56,8.80 -11.93,8.26 -12.93,6.42 -13.67,4.46 -13.76,4.10"/>
        <lane id="ring3_4_1" index="1" speed="8.33" length="3.40" width="4.16" shape="-8.69,5.52 -9.13,4.68 -9.36,4.09"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-12.30,-1.59 -12.06,-3.40 -11.59,-5.17 -10.90,-6.86 -10.01,-8.46 -8.93,-9.93 -7.67,-11.25 -6.26,-12.41 -4.72,-13.39 -3.06,-14.17 -1.32,-14.73">
        <lane id="ring4_5_0" index="0" speed="8.33" length="8.57" width="4.16" shape="-13.39,-6.28 -12.78,-7.76 -11.76,-9.59 -10.53,-11.27 -9.09,-12.78 -7.48,-14.10 -6.66,-14.62"/>
        <lane id="ring4_5_1" index="1" speed="8.33" length="8.57" width="4.16" shape="-9.13,-5.68 -9.02,-5.96 -8.26,-7.33 -7.33,-8.59 -6.25,-9.72 -5.30,-10.51"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="-1.84,-16.74 0.23,-17.14 2.34,-17.27 4.44,-17.14 6.52,-16.74 8.52,-16.08 10.43,-15.18 12.21,-14.05">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="4.00" shape="8.91,-16.15 9.08,-16.04"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="12.21,-14.05 13.82,-12.71 15.25,-11.18 16.48,-9.48 17.49,-7.64 18.26,-5.70 18.78,-3.67 19.05,-1.59 19.05,0.51">
        <lane id="ring6_0_0" index="0" speed="8.33" length="4.25" width="4.00" shape="16.57,-9.32 17.49,-7.64 18.26,-5.70 18.32,-5.46"/>
    </edge>

    <junction id="j0" type="priority" x="-1.63" y="26.11" z="0.15" incLanes="e21r_0" intLanes=":j0_0_0" shape="-1.60,25.86,0.15 -5.59,25.52,0.15 -5.62,25.77,0.15 -1.64,26.18,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="-25.70" y="8.90" z="0.14" incLanes="e25_0" intLanes=":j1_0_0" shape="-22.57,12.81,0.14 -23.43,8.40,0.14 -26.38,9.06,0.14 -25.35,13.45,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="dead_end" x="486.54" y="-134.56" z="0.14" incLanes="e27r_0" intLanes="" shape="486.54,-134.56,0.14 485.61,-137.93,0.14 486.54,-134.56,0.14"/>
    <junction id="j11" type="priority" x="81.89" y="-22.90" z="0.14" incLanes="e27_0 e17_0" intLanes=":j11_0_0 :j11_1_0" shape="83.00,-19.58,0.14 81.06,-26.30,0.14 80.78,-26.22,0.14 82.71,-19.50,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j12" type="dead_end" x="-73.24" y="22.21" z="0.14" incLanes="e28_0" intLanes="" shape="-73.24,22.21,0.14 -71.60,26.54,0.14 -73.24,22.21,0.14"/>
    <junction id="j13" type="priority" x="45.00" y="-11.57" z="0.14" incLanes="e17r_0 e12_0" intLanes=":j13_0_0 :j13_1_0" shape="60.92,-12.90,0.14 58.80,-19.56,0.14 52.54,-17.78,0.14 47.82,-16.82,0.14 43.87,-16.32,0.14 39.89,-15.89,0.14 35.11,-15.16,0.14 28.75,-13.77,0.14 32.18,-3.01,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="-2.42" y="49.27" z="0.15" incLanes="e18_0_0 e16r_0" intLanes=":j14_0_0 :j14_1_0" shape="5.45,29.81,0.15 -5.89,29.09,0.15 -6.35,37.52,0.15 -6.61,43.78,0.15 -6.86,48.93,0.15 -7.31,54.05,0.15 -8.16,60.23,0.15 -9.59,68.55,0.15 -2.13,69.92,0.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="-44.86" y="12.44" z="0.14" incLanes="e4_0 e28r_0" intLanes=":j15_0_0 :j15_1_0" shape="-29.01,14.31,0.14 -32.48,4.13,0.14 -60.26,13.90,0.14 -57.69,21.61,0.14 -51.69,19.68,0.14 -47.22,18.39,0.14 -43.49,17.47,0.14 -39.73,16.66,0.14 -35.16,15.69,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j16" type="priority" x="6.81" y="-54.69" z="0.07" incLanes="e9r_0 e24_0" intLanes=":j16_0_0 :j16_1_0" shape="12.70,-73.01,0.07 5.72,-73.57,0.07 0.04,-36.35,0.07 10.40,-35.96,0.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="29.78" y="-6.52" z="0.14" incLanes="e5r_0_0" intLanes=":j2_0_0" shape="31.22,-2.71,0.14 29.98,-6.58,0.14 27.11,-5.64,0.14 28.43,-1.69,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j3" type="priority" x="-26.35" y="5.99" z="0.14" incLanes="e15r_0" intLanes=":j3_0_0" shape="-24.22,5.25,0.14 -25.47,1.76,0.14 -28.25,2.71,0.14 -27.07,6.23,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j4" type="dead_end" x="54.91" y="-662.26" z="0.14" incLanes="e9_0" intLanes="" shape="54.91,-662.26,0.14 51.42,-662.53,0.14 54.91,-662.26,0.14"/>
    <junction id="j5" type="priority" x="1.37" y="28.95" z="0.15" incLanes="e18_1_0" intLanes=":j5_0_0" shape="6.33,25.34,0.15 2.19,24.48,0.15 1.51,28.20,0.15 5.61,28.95,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="6.14" y="-23.77" incLanes="e10r_0" intLanes=":j6_0_0" shape="9.91,-26.09 6.43,-26.51 5.67,-19.54 11.26,-24.59 10.46,-24.76 10.19,-24.97 10.00,-25.26 9.91,-25.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="6.74" y="-31.75" z="0.14" incLanes="e22_0" intLanes=":j7_0_0" shape="10.24,-31.77,0.14 6.75,-31.89,0.14 6.73,-31.61,0.14 10.23,-31.47,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="3.86" y="-31.72" incLanes="e11r_0" intLanes=":j8_0_0" shape="3.94,-32.46 -0.38,-32.91 -0.67,-31.82 -1.08,-31.09 -1.26,-30.63 -1.37,-29.98 3.65,-29.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="dead_end" x="-72.75" y="531.77" z="0.15" incLanes="e16_0" intLanes="" shape="-72.75,531.77,0.15 -68.79,532.34,0.15 -72.75,531.77,0.15"/>
    <junction id="ring0" type="priority" x="19.05" y="0.51" incLanes="e5r_1_0 ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="24.56,0.30 23.75,-3.95 22.20,-3.55 21.58,-3.70 21.08,-4.06 20.67,-4.66 20.38,-5.47 16.21,-5.44 17.00,-3.31 17.42,-1.64 17.51,-0.20 17.29,1.25 16.76,2.92 15.95,5.06 20.04,5.59 21.09,3.15 21.63,2.37 22.32,1.71 23.26,1.06">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="7.18" y="15.51" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="3.49,21.01 7.94,21.10 9.02,18.56 9.53,17.71 10.17,16.97 11.07,16.21 12.34,15.31 10.89,11.46 9.12,12.54 7.37,13.37 5.63,13.94 3.92,14.25 2.23,14.31 0.62,14.12 1.53,18.18 3.00,18.56 3.43,18.96 3.65,19.50 3.67,20.19">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-4.14" y="14.93" incLanes="ring1_2_0 e3r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="0.77,18.14 2.08,14.20 -7.66,10.52 -9.45,14.13 -6.15,20.11 -1.91,20.92 -2.22,19.27 -1.93,18.72 -1.33,18.35 -0.43,18.16">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-7.73" y="12.87" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0 :ring3_1_1" shape="-4.60,16.93 -2.39,13.57 -7.22,3.84 -12.97,10.42 -10.15,13.25 -10.29,18.17">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-14.38" y="-1.74" incLanes="e7r_0 ring3_4_0 ring3_4_1" intLanes=":ring4_0_0 :ring4_1_0 :ring4_1_1" shape="-6.96,-5.38 -15.51,-6.57 -16.60,-4.09 -17.11,-3.30 -17.76,-2.62 -18.65,-1.94 -19.91,-1.14 -19.12,2.69 -17.63,2.20 -17.05,2.32 -16.56,2.68 -16.18,3.27 -15.89,4.11 -7.09,4.09 -8.20,0.95 -8.32,-0.63 -8.16,-2.21 -7.70,-3.79">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="-1.84" y="-16.74" incLanes="ring4_5_0 ring4_5_1" intLanes=":ring5_0_0 :ring5_1_0" shape="11.68,-12.02 11.26,-17.00 8.55,-18.30 6.48,-19.36 4.52,-20.46 3.09,-21.44 2.62,-22.11 -2.63,-22.56 -3.86,-19.97 -4.40,-19.09 -5.06,-18.33 -6.00,-17.56 -7.34,-16.65 -4.60,-8.39">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="12.21" y="-14.05" incLanes="e20_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0 :ring6_2_0" shape="15.18,-7.69 17.92,-10.90 15.78,-13.53 16.34,-18.20 15.50,-19.02 15.31,-19.41 15.16,-19.83 14.97,-20.34 14.60,-21.04 8.29,-20.54 9.22,-19.19 9.18,-18.79 8.80,-18.57 8.08,-18.53 7.12,-18.65 4.89,-15.02 7.12,-14.44 9.15,-13.60 10.97,-12.51 12.58,-11.16 13.98,-9.55">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>

    <connection from="e10r" to="e20" fromLane="0" toLane="0" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e11r" to="e24" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e12" to="e17" fromLane="0" toLane="0" shape="29.39,-11.76 29.09,-13.85 29.56,-13.95 30.01,-14.06 30.47,-14.17 31.93,-10.79 32.59,-10.46 33.08,-10.59 33.56,-10.72 34.05,-10.84 34.53,-10.95 35.02,-11.06 35.51,-11.17 36.00,-11.27 36.49,-11.37 36.98,-11.46 37.47,-11.55 37.97,-11.63 38.46,-11.70 38.96,-11.77 44.72,-12.58 45.21,-12.65 45.71,-12.72 46.20,-12.80 46.69,-12.88 47.19,-12.97 47.68,-13.05 48.17,-13.14 48.66,-13.24 49.15,-13.33 49.64,-13.43 50.13,-13.54 50.62,-13.64 51.11,-13.75 51.60,-13.86 52.08,-13.98 52.57,-14.10 53.05,-14.22 53.54,-14.34 54.02,-14.47 54.50,-14.60 54.99,-14.73 55.47,-14.87 55.95,-15.00 56.43,-15.15 56.91,-15.29 57.38,-15.44 56.60,-19.53 58.46,-20.62 59.33,-17.90" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e15r" to="e7r" fromLane="0" toLane="0" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e21r" fromLane="0" toLane="0" shape="-7.83,68.87 -7.50,66.80 -6.92,66.40 -5.26,66.19 -5.08,65.20 -4.92,64.22 -4.75,63.23 -4.60,62.24 -4.52,61.74 -4.37,60.75 -4.23,59.76 -4.09,58.77 -4.03,58.27 -3.90,57.28 -3.77,56.29 -3.65,55.29 -3.54,54.30 -3.43,53.30 -3.38,52.80 -3.28,51.81 -3.19,50.81 -3.10,49.81 -2.83,46.65 -2.75,45.65 -2.63,44.15 -2.55,43.16 -2.40,41.16 -2.26,39.16 -2.16,37.67 -2.03,35.67 -1.97,34.67 -1.78,31.45 -1.69,29.99 -1.65,29.36 -3.90,29.21" via=":j14_1_0" dir="s" state="M"/>
    <connection from="e17" to="e27r" fromLane="0" toLane="0" via=":j11_1_0" dir="s" state="M"/>
    <connection from="e17r" to="e5r_0" fromLane="0" toLane="0" shape="60.39,-14.56 58.47,-13.68 50.39,-11.10 49.45,-10.80 48.50,-10.49 46.60,-9.87 45.66,-9.56 43.77,-8.93 42.36,-8.45 39.88,-7.61 39.40,-7.45 38.45,-7.13 37.96,-6.97 37.00,-6.66 36.04,-6.36 35.55,-6.21 34.59,-5.91 34.10,-5.76 33.52,-5.59 33.04,-5.44 32.58,-5.29 31.56,-4.95" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e18_0" to="e16" fromLane="0" toLane="0" shape="3.36,29.67 3.18,30.58 3.02,31.56 2.94,32.05 2.83,32.73 2.67,33.73 2.50,34.72 2.33,35.72 2.15,36.72 1.96,37.71 1.77,38.71 0.01,47.57 -0.18,48.55 -0.47,50.02 -0.84,51.97 -1.03,52.95 -3.71,67.49 -4.09,69.56" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e18_1" to="e18_0" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e20" to="ring6_0" fromLane="0" toLane="0" via=":ring6_0_0" dir="R" state="m" visibility="9.00"/>
    <connection from="e21r" to="e3r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e22" to="e10r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e24" to="e9" fromLane="0" toLane="0" shape="2.22,-36.27 2.41,-37.41 2.56,-38.40 2.64,-38.91 3.04,-41.30 3.36,-43.20 3.69,-45.10 4.01,-46.99 4.33,-48.89 4.66,-50.78 4.89,-52.12 5.05,-53.10 5.29,-54.58 5.38,-55.15 5.44,-55.55 5.59,-56.54 5.74,-57.52 5.88,-58.50 6.08,-59.98 6.21,-60.97 6.34,-61.95 6.52,-63.43 6.69,-64.91 6.79,-65.90 6.95,-67.38 7.04,-68.37 7.13,-69.36 7.26,-70.85 7.30,-71.34 7.47,-73.43" via=":j16_1_0" dir="s" state="M"/>
    <connection from="e25" to="e4" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e27" to="e17r" fromLane="0" toLane="0" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e28r" to="e15r" fromLane="0" toLane="0" shape="-59.70,15.56 -58.35,14.86 -57.78,14.67 -55.58,14.49 -53.61,15.67 -51.71,15.04 -50.29,14.56 -48.87,14.08 -47.92,13.75 -47.74,13.69 -46.50,13.26 -45.56,12.93 -44.62,12.60 -43.20,12.10 -37.71,10.15 -36.77,9.81 -35.35,9.32 -34.41,8.99 -32.52,8.34 -31.20,7.89 -31.88,5.89" via=":j15_1_0" dir="s" state="M"/>
    <connection from="e3r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e4" to="e28" fromLane="0" toLane="0" shape="-29.74,12.16 -39.28,14.43 -40.25,14.66 -41.70,15.01 -47.07,16.34 -53.24,17.86 -53.70,17.97 -54.16,18.09 -54.62,18.22 -55.08,18.35 -55.53,18.49 -55.99,18.63 -56.45,18.77 -57.01,18.96 -58.42,19.42" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e5r_0" to="e5r_1" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e5r_1" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e7r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e9r" to="e22" fromLane="0" toLane="0" shape="10.95,-73.15 10.78,-71.06 9.97,-67.17 8.36,-65.80 8.28,-64.80 8.21,-63.80 8.07,-61.80 7.97,-60.31 7.87,-58.81 7.75,-56.81 7.66,-55.31 7.64,-54.86 6.87,-40.83 6.82,-39.83 6.77,-38.83 6.72,-37.83 6.68,-36.83 6.65,-36.10 8.65,-36.02" via=":j16_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e18_1" fromLane="0" toLane="0" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e25" fromLane="0" toLane="0" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="1" via=":ring3_1_1" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="1" toLane="1" via=":ring4_1_1" dir="s" state="M"/>
    <connection from="ring4_5" to="e11r" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="1" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="e12" fromLane="0" toLane="0" via=":ring6_1_0" dir="r" state="M"/>
    <connection from="ring5_6" to="ring6_0" fromLane="0" toLane="0" via=":ring6_2_0" dir="s" state="M"/>
    <connection from="ring6_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e3r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e17r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_1" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_1" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_1" to="e21r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_1" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_1" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e5r_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_0" to="e7r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e18_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e10r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e18_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring5_0" to="e11r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_0" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring6_1" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_2" to="ring6_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0"/>

</net>
