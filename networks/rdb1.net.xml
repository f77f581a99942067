<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T14:08:08.943055+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/networks/src/rdb1/rdb1.nod.xml"/>
        <edge-files value="/work/main/networks/src/rdb1/rdb1.edg.xml"/>
        <connection-files value="/work/main/networks/src/rdb1/rdb1.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/.rdb1.t2aoyxaa.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-28.65,-32.68,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.96" width="6.53" shape="10.68,-24.30 10.81,-21.34"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.33" width="6.04" shape="9.64,-28.84 9.75,-28.53"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.98" width="4.11" shape="-3.43,20.07,0.16 -4.87,22.67,0.16"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.94" width="4.31" shape="27.56,3.32,0.18 24.63,3.23"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.03" length="9.76" width="4.61" shape="-12.39,-14.72 -15.32,-18.61,0.00 -17.00,-20.76,0.01 -17.41,-21.17,0.01 -16.55,-19.84,0.01"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.82" width="4.33" shape="-1.99,17.54 -3.39,19.98,0.16"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.30" shape="23.53,-4.45 26.45,-3.77,0.15"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.08" shape="30.40,-2.94,0.15 33.30,-2.17,0.15"/>
    </edge>
    <edge id=":j18_0" function="internal">
        <lane id=":j18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.80" width="4.99" shape="-7.38,26.92,0.16 -9.66,29.97,0.16 -9.93,30.34,0.15 -10.20,30.72,0.15 -10.45,31.10,0.15 -10.70,31.48,0.15 -10.94,31.86,0.15 -11.18,32.25,0.15 -11.41,32.65,0.15 -11.63,33.05,0.15 -11.84,33.45,0.15 -12.05,33.85,0.15 -12.25,34.26,0.15 -12.44,34.67,0.15 -12.63,35.08,0.15 -12.81,35.49,0.15 -12.99,35.92,0.15 -13.11,36.21,0.15 -13.38,36.89,0.15 -14.17,38.84,0.15"/>
    </edge>
    <edge id=":j18_1" function="internal">
        <lane id=":j18_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.70" width="3.67" shape="-18.09,37.23,0.15 -17.30,35.29,0.15 -16.64,33.66,0.15 -16.51,33.34,0.15 -16.26,32.72,0.15 -15.70,31.33,0.15 -14.45,28.25,0.15 -13.88,26.86,0.15 -13.49,25.93,0.15 -12.91,24.55,0.15"/>
    </edge>
    <edge id=":j19_0" function="internal">
        <lane id=":j19_0_0" index="0" allow="emergency authority" speed="2.86" length="3.95" width="4.27" shape="-24.04,-35.10,0.01 -24.21,-36.31,0.01 -23.93,-37.01,0.00 -23.20,-37.21,0.00 -22.02,-36.90"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.46" width="4.01" shape="60.27,14.41,0.15 56.50,12.90,0.15 50.10,10.33,0.15 49.20,9.97,0.15 48.28,9.59,0.15 46.90,9.01,0.15 45.98,8.62,0.15 45.07,8.23,0.15 44.29,7.91,0.15 43.69,7.65,0.16 42.43,7.11,0.16 41.99,6.93,0.17 41.55,6.75,0.17 41.10,6.58,0.17 40.66,6.41,0.17 40.21,6.24,0.17 39.76,6.08,0.17 39.30,5.93,0.17 38.85,5.78,0.18 38.39,5.64,0.18 37.93,5.50,0.18 37.47,5.37,0.18 37.01,5.25,0.18 36.54,5.13,0.18 36.08,5.02,0.18 35.60,4.92,0.18"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.32" length="3.42" width="8.41" shape="60.27,14.41,0.15 59.62,14.10,0.15 58.86,13.61,0.15 58.13,12.92,0.15 57.67,12.28,0.15"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.32" length="12.70" width="8.41" shape="57.67,12.28,0.15 57.54,12.10,0.15 57.09,11.16,0.15 56.83,10.14,0.15 56.76,9.06,0.15 56.90,8.06,0.15 57.03,6.81,0.15 57.10,6.50,0.15 57.24,5.85,0.15 57.46,5.13,0.15 57.73,4.43,0.15 58.07,3.75,0.15 58.46,3.10,0.15 58.91,2.48,0.15 59.42,1.90,0.15 59.98,1.37,0.15 60.55,0.93,0.15"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.64" width="8.41" shape="36.82,-1.06,0.15 37.91,-0.76,0.15 38.41,-0.57,0.15 38.90,-0.38,0.15 39.40,-0.17,0.15 39.89,0.04,0.15 40.38,0.26,0.15 40.87,0.49,0.15 41.35,0.72,0.15 41.83,0.96,0.15 42.30,1.21,0.15 42.78,1.46,0.15 43.21,1.68,0.15 43.64,1.90,0.15 44.07,2.12,0.15 44.50,2.33,0.15 44.94,2.54,0.15 45.37,2.74,0.15 45.81,2.94,0.15 46.25,3.14,0.15 46.68,3.34,0.15 47.12,3.54,0.15 47.56,3.73,0.15 48.15,3.98,0.15 48.32,4.63,0.15 47.85,7.05,0.15 48.33,7.22,0.15 48.81,7.38,0.15 49.31,7.52,0.15 49.80,7.63,0.15 50.30,7.74,0.15 50.80,7.82,0.15 51.31,7.88,0.15 51.82,7.93,0.15 52.33,7.95,0.15 52.84,7.96,0.15 53.35,7.95,0.15 53.86,7.92,0.15 54.36,7.87,0.15 54.87,7.81,0.15 55.37,7.72,0.15 55.87,7.62,0.15 56.36,7.50,0.15 56.64,7.42,0.15 57.94,7.05,0.15 58.42,6.90,0.15 58.90,6.74,0.15 59.38,6.56,0.15 59.85,6.37,0.15 60.32,6.17,0.15 60.78,5.96,0.15 61.23,5.73,0.15 61.68,5.49,0.15 62.12,5.23,0.15 62.55,4.97,0.15 62.97,4.69,0.15 63.14,4.58,0.15"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.55" width="5.50" shape="36.82,-1.06,0.15 37.91,-0.76,0.15 38.41,-0.57,0.15 38.90,-0.38,0.15 39.40,-0.17,0.15 39.89,0.04,0.15 40.38,0.26,0.15 40.87,0.49,0.15 41.35,0.72,0.15 41.83,0.96,0.15 42.30,1.21,0.15 42.78,1.46,0.15 43.21,1.68,0.15 43.64,1.90,0.15 44.07,2.12,0.15 44.50,2.33,0.15 44.94,2.54,0.15 45.37,2.74,0.15 45.81,2.94,0.15 46.24,3.14,0.15 46.68,3.34,0.15 47.12,3.54,0.15 47.56,3.73,0.15 48.01,3.92,0.15 48.15,3.99,0.15 48.44,4.11,0.15 48.89,4.30,0.15 49.33,4.48,0.15 49.77,4.66,0.15 50.22,4.84,0.15 50.66,5.02,0.15 51.11,5.20,0.15 51.50,5.36,0.15 52.01,5.56,0.15 58.42,8.12,0.15 62.19,9.63,0.15"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="4.01" shape="35.31,4.85,0.18 35.02,4.80,0.18"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="4.01" shape="30.86,3.89,0.18 30.56,3.83,0.18"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.05" width="9.45" shape="64.02,-2.58,0.15 64.45,-3.36,0.15 64.64,-3.96,0.15 64.82,-4.56,0.15 65.24,-5.36,0.15"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.70" width="4.30" shape="-9.41,-22.41 -7.49,-20.51"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.23" width="3.82" shape="-10.18,18.24,0.15 -10.11,18.09"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.42" width="3.82" shape="-13.06,24.90,0.15 -12.17,22.65,0.15"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.98" width="4.00" shape="20.49,3.88 17.71,4.83 15.92,5.78 14.31,7.05 12.07,9.00"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="11.36" width="4.00" shape="17.05,-0.77 16.58,2.40 15.78,4.77 14.38,6.81 12.07,9.00"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.74" width="4.57" shape="8.61,11.08 5.67,12.12 3.42,12.79 1.41,13.79 -0.83,15.83"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="4.80" width="4.00" shape="8.61,11.08 7.29,11.60 6.36,11.87 5.39,12.00 3.97,12.14"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="10.35" width="4.00" shape="-3.47,10.33 -6.07,8.81 -7.61,7.36 -8.65,5.45 -9.72,2.59"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.64" width="4.00" shape="-8.52,12.03 -8.35,9.18 -8.39,7.21 -8.80,5.29 -9.72,2.59"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.42" width="4.62" shape="-10.20,-3.66 -9.75,-6.42 -9.64,-8.38 -10.05,-10.25 -11.19,-12.76"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="10.22" width="4.00" shape="-10.20,-3.66 -9.53,-6.44 -8.49,-8.81 -7.07,-10.76 -5.28,-12.30"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.34" width="4.00" shape="-4.48,-18.15 -2.14,-16.69 -0.40,-15.87 1.46,-15.46 4.21,-15.25"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="10.05" width="4.00" shape="-5.11,-12.41 -2.64,-14.04 -0.76,-14.95 1.27,-15.30 4.21,-15.25"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.71" width="4.00" shape="10.77,-18.84 11.00,-15.78 11.64,-13.63 12.84,-11.69 14.76,-9.24"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="12.42" width="4.00" shape="4.31,-15.25 7.17,-14.76 9.87,-13.59 12.40,-11.75 14.76,-9.24"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.09" width="4.39" shape="14.94,-9.01 16.33,-7.47 17.50,-6.64 18.86,-6.06 20.82,-5.29"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="1.68" width="4.00" shape="14.94,-9.01 15.23,-8.60 15.38,-8.30 15.51,-7.97 15.73,-7.53"/>
    </edge>

    <edge id="e0" from="j6" to="j18" priority="1" shape="-22.55,52.75,0.15 -16.47,37.89,0.15">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="3.50" shape="-24.17,52.09,0.15 -18.09,37.23,0.15"/>
    </edge>
    <edge id="e0r" from="j18" to="j6" priority="1" shape="-16.47,37.89,0.15 -22.55,52.75,0.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="4.99" shape="-14.16,38.83,0.15 -20.24,53.69,0.15"/>
    </edge>
    <edge id="e10r" from="j7" to="ring4" priority="1" spreadType="center" shape="-7.93,-20.94 -6.40,-19.43 -6.85,-19.99 -5.70,-19.03 -4.67,-18.27 -3.90,-17.78 -2.34,-16.84 -2.00,-16.65 -1.67,-16.48 -1.35,-16.30 -1.03,-16.14 -0.71,-16.00 -0.38,-15.86 -0.05,-15.73 0.27,-15.61 0.69,-15.07">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.26" width="4.30" shape="-7.49,-20.51 -6.40,-19.43 -6.85,-19.99 -5.70,-19.03 -4.67,-18.27 -4.48,-18.15"/>
    </edge>
    <edge id="e12r" from="j8" to="ring2" priority="1" spreadType="center" shape="-10.11,18.09 -10.03,17.93 -9.84,17.50 -9.65,17.07 -9.50,16.67 -9.34,16.22 -9.18,15.79 -9.05,15.36 -8.78,14.46 -9.07,15.14 -8.95,14.68 -8.85,14.24 -8.75,13.79 -8.67,13.35 -8.61,12.90 -8.55,12.45 -8.52,12.00 -8.49,11.55 -8.49,11.09 -8.50,10.64 -8.52,10.19 -8.57,9.74 -8.62,9.36 -8.77,8.36 -8.95,7.36 -9.23,5.85 -9.15,4.16">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.77" width="3.82" shape="-10.11,18.09 -10.03,17.93 -9.84,17.50 -9.65,17.07 -9.50,16.67 -9.34,16.22 -9.18,15.79 -9.05,15.36 -8.78,14.46 -9.07,15.14 -8.95,14.68 -8.85,14.24 -8.75,13.79 -8.67,13.35 -8.61,12.90 -8.55,12.45 -8.52,12.03"/>
    </edge>
    <edge id="e13r" from="ring6" to="j15" priority="1" spreadType="center" shape="14.76,-9.24 15.60,-9.20 16.00,-8.86 16.39,-8.51 16.79,-8.17 17.27,-7.73 17.60,-7.42 17.92,-7.14 18.25,-6.87 18.59,-6.61 18.94,-6.36 19.29,-6.12 19.66,-5.90 20.03,-5.68 20.42,-5.48 20.81,-5.29 21.21,-5.12 21.62,-4.96 22.03,-4.83 22.45,-4.70 24.06,-4.32 24.27,-4.28">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.84" width="4.39" shape="20.82,-5.29 21.21,-5.12 21.62,-4.96 22.03,-4.83 22.45,-4.70 23.53,-4.45"/>
    </edge>
    <edge id="e15r" from="j20" to="j3" priority="1" shape="36.02,2.95,0.18 35.57,2.86,0.18">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="4.01" shape="35.63,4.92,0.18 35.31,4.85,0.18"/>
    </edge>
    <edge id="e16r" from="j19" to="j7" priority="1" shape="-11.95,-22.02 -11.56,-21.57 -11.22,-21.20 -10.87,-20.84 -10.52,-20.48">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.21" width="4.27" shape="-22.02,-36.90 -9.97,-22.99 -9.67,-22.67 -9.41,-22.41"/>
    </edge>
    <edge id="e17" from="j9" to="j8" priority="1" shape="-11.01,24.78,0.15 -10.36,23.27,0.15 -9.95,22.36,0.15 -9.69,21.77,0.15 -9.28,20.86,0.15 -8.87,19.95,0.15 -8.45,19.05,0.15">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.84" width="3.82" shape="-12.17,22.65,0.15 -12.11,22.50,0.15 -11.69,21.58,0.15 -11.43,20.99,0.15 -11.02,20.08,0.15 -10.61,19.15,0.15 -10.18,18.24,0.15"/>
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" spreadType="center" shape="10.84,-22.03 10.83,-21.85 10.81,-21.39 10.79,-20.78 10.76,-19.68 10.76,-19.23 10.77,-18.78 10.79,-18.34 10.82,-17.89 10.86,-17.44 10.90,-17.00 10.96,-16.56 11.02,-16.12 11.09,-15.68 11.17,-15.24 11.26,-14.80 11.35,-14.39 11.45,-14.02 11.55,-13.68 11.67,-13.35 11.51,-12.64">
        <lane id="e19r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.50" width="6.53" shape="10.81,-21.34 10.79,-20.78 10.76,-19.68 10.76,-19.23 10.77,-18.84"/>
    </edge>
    <edge id="e22r" from="j18" to="j9" priority="1" shape="-11.22,25.27,0.15 -11.01,24.78,0.15">
        <lane id="e22r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.67" shape="-13.14,25.09,0.15 -13.06,24.90,0.15"/>
    </edge>
    <edge id="e25" from="j11" to="ring0" priority="1" spreadType="center" shape="25.39,3.27 24.88,3.24 24.42,3.23 23.98,3.23 21.93,3.32 23.55,3.25 23.38,3.27 22.92,3.32 22.48,3.39 22.04,3.47 21.60,3.57 21.17,3.67 20.75,3.80 20.32,3.93 19.91,4.08 19.49,4.24 19.09,4.42 18.69,4.61 18.30,4.81 17.90,5.03 17.62,5.19 17.19,5.44 16.78,5.70 16.37,5.97 15.97,6.24 15.56,6.52 15.16,6.80 14.30,6.73">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.46" width="4.31" shape="24.63,3.23 24.42,3.23 23.98,3.23 21.93,3.32 23.55,3.25 23.38,3.27 22.92,3.32 22.48,3.39 22.04,3.47 21.60,3.57 21.17,3.67 20.75,3.80 20.49,3.88"/>
    </edge>
    <edge id="e27r" from="j14" to="j10" priority="1" shape="-5.01,18.39,0.16 -6.01,20.37,0.16">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.33" shape="-3.39,19.98,0.16 -3.43,20.07,0.16"/>
    </edge>
    <edge id="e29r" from="j4" to="j11" priority="1" shape="31.12,1.90,0.18 30.36,1.74,0.18 29.87,1.65,0.18 29.20,1.53,0.18 28.71,1.44,0.18 28.21,1.37,0.18 27.00,1.24,0.18">
        <lane id="e29r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.05" width="4.01" shape="30.56,3.83,0.18 29.97,3.71,0.18 29.51,3.62,0.18 28.84,3.50,0.18 28.39,3.42,0.18 27.98,3.36,0.18 27.56,3.32,0.18"/>
    </edge>
    <edge id="e2r" from="j10" to="j18" priority="1" shape="-6.04,20.44,0.16 -7.77,23.85,0.16 -8.01,24.29,0.16 -8.28,24.71,0.16 -8.47,24.97,0.16 -8.77,25.37,0.16 -9.09,25.76,0.16 -9.53,26.30,0.16">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.94" width="4.11" shape="-4.87,22.67,0.16 -5.94,24.79,0.16 -6.24,25.34,0.16 -6.58,25.86,0.16 -6.82,26.19,0.16 -7.15,26.64,0.16 -7.38,26.92,0.16"/>
    </edge>
    <edge id="e30" from="j17" to="j1" priority="1" shape="-4.17,-32.60 1.74,-30.81 2.21,-30.67 2.69,-30.51 3.16,-30.36 3.63,-30.19 4.10,-30.02 4.57,-29.85 5.53,-29.48 5.90,-29.27 6.25,-28.93 6.49,-28.55 6.70,-28.10 6.85,-27.67">
        <lane id="e30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.17" width="6.04" shape="-3.29,-35.49 2.61,-33.70 3.12,-33.55 3.63,-33.38 4.13,-33.22 4.66,-33.03 5.13,-32.86 5.64,-32.68 6.74,-32.25 7.73,-31.71 8.61,-30.85 9.14,-29.99 9.50,-29.24 9.64,-28.84"/>
    </edge>
    <edge id="e32" from="ring3" to="j12" priority="1" spreadType="center" shape="-9.25,-7.10 -9.73,-7.73 -9.79,-8.15 -9.85,-8.58 -9.92,-9.00 -10.01,-9.42 -10.11,-9.84 -10.22,-10.26 -10.35,-10.67 -10.48,-11.08 -10.63,-11.49 -10.79,-11.89 -10.97,-12.29 -11.15,-12.68 -11.35,-13.07 -11.56,-13.45 -11.79,-13.82 -12.02,-14.19 -12.27,-14.56 -12.45,-14.80 -12.66,-15.08 -12.05,-14.62 -12.18,-14.78">
        <lane id="e32_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.30" width="4.62" shape="-11.19,-12.76 -11.35,-13.07 -11.56,-13.45 -11.79,-13.82 -12.02,-14.19 -12.27,-14.56 -12.39,-14.72"/>
    </edge>
    <edge id="e33r" from="j16" to="j20" priority="1" shape="31.41,-0.52,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.31,0.93,0.15 36.61,1.05,0.15">
        <lane id="e33r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.70" width="4.08" shape="33.30,-2.17,0.15 33.48,-2.13,0.15 34.04,-1.97,0.15 34.52,-1.83,0.15 35.04,-1.68,0.15 35.55,-1.50,0.15 36.05,-1.34,0.15 36.55,-1.16,0.15 36.82,-1.06,0.15"/>
    </edge>
    <edge id="e35" from="j12" to="j19" priority="1" shape="-12.86,-19.14,0.01 -13.36,-19.64,0.01 -13.64,-20.07,0.01 -13.93,-20.49,0.01">
        <lane id="e35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.04" width="4.61" shape="-16.55,-19.84,0.01 -15.33,-18.04,0.01 -15.74,-18.66,0.01 -25.81,-33.52,0.01"/>
        <lane id="e35_1" index="1" allow="emergency authority" speed="13.89" length="21.04" width="0.22" shape="-14.81,-21.57,0.01 -13.45,-19.57,0.01 -13.73,-20.01,0.01 -24.04,-35.10,0.01"/>
    </edge>
    <edge id="e36" from="j13" to="j20" priority="1" shape="81.78,20.46,0.15 61.16,12.19,0.15">
        <lane id="e36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="4.78" shape="80.89,22.68,0.15 60.27,14.41,0.15"/>
    </edge>
    <edge id="e36r" from="j20" to="j13" priority="1" shape="61.16,12.19,0.15 81.78,20.46,0.15">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="5.50" shape="62.18,9.64,0.15 82.80,17.91,0.15"/>
    </edge>
    <edge id="e38r" from="ring1" to="j14" priority="1" spreadType="center" shape="5.81,11.95 5.39,12.70 4.87,12.90 4.35,13.10 3.83,13.29 3.31,13.46 3.04,13.54 2.63,13.66 2.27,13.78 1.92,13.92 1.57,14.07 1.22,14.24 0.89,14.43 0.56,14.63 0.24,14.86 -0.07,15.10 -0.37,15.36 -0.65,15.63 -0.92,15.93 -1.18,16.23 -1.41,16.56 -1.63,16.90 -2.36,18.20 -2.27,18.01 -2.34,18.15">
        <lane id="e38r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.07" width="4.57" shape="-0.83,15.83 -0.92,15.93 -1.18,16.23 -1.41,16.56 -1.63,16.90 -1.99,17.54"/>
    </edge>
    <edge id="e40r" from="j15" to="j16" priority="1" shape="25.29,-1.82,0.15 26.78,-1.51,0.15 29.84,-0.86,0.15 31.41,-0.52,0.15">
        <lane id="e40r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.03" width="4.30" shape="26.45,-3.77,0.15 27.22,-3.61,0.15 30.29,-2.96,0.15 30.40,-2.94,0.15"/>
    </edge>
    <edge id="e6r" from="j1" to="j0" priority="1" shape="6.85,-27.67 7.24,-26.56 7.40,-26.08 7.51,-25.60 7.60,-25.11 7.65,-24.61 7.67,-24.11 7.66,-23.66">
        <lane id="e6r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.36" width="6.04" shape="9.75,-28.53 10.09,-27.55 10.31,-26.90 10.47,-26.21 10.59,-25.53 10.66,-24.82 10.68,-24.30"/>
    </edge>
    <edge id="e7r" from="j5" to="j2" priority="1" shape="68.38,-1.52,0.15 69.47,-3.20,0.15 69.73,-3.62,0.15 70.00,-4.05,0.15 70.26,-4.47,0.15 70.52,-4.90,0.15 70.77,-5.33,0.15 71.03,-5.76,0.15 71.28,-6.19,0.15 71.53,-6.62,0.15 71.78,-7.06,0.15 72.02,-7.49,0.15 72.27,-7.93,0.15 72.51,-8.37,0.15 72.75,-8.81,0.15 72.99,-9.25,0.15 73.22,-9.69,0.15 73.45,-10.13,0.15 73.68,-10.58,0.15 73.91,-11.02,0.15 74.13,-11.47,0.15 74.36,-11.92,0.15 74.58,-12.36,0.15 74.80,-12.81,0.15 75.01,-13.27,0.15 75.23,-13.72,0.15 75.44,-14.17,0.15 75.65,-14.63,0.15 75.85,-15.08,0.15 78.00,-19.88,0.15 78.21,-20.33,0.15 78.43,-20.79,0.15 78.64,-21.24,0.15 78.87,-21.68,0.15 79.10,-22.13,0.15 79.34,-22.57,0.15 79.58,-23.00,0.15 79.83,-23.44,0.15 80.08,-23.87,0.15 80.34,-24.30,0.15 80.60,-24.72,0.15 80.87,-25.14,0.15 81.15,-25.56,0.15 81.43,-25.97,0.15 81.71,-26.38,0.15 82.01,-26.79,0.15 82.30,-27.19,0.15 82.60,-27.59,0.15 82.91,-27.99,0.15 83.22,-28.38,0.15 83.54,-28.76,0.15 83.86,-29.15,0.15 84.19,-29.52,0.15 84.52,-29.90,0.15 84.86,-30.27,0.15 85.20,-30.63,0.15 85.54,-30.99,0.15 85.89,-31.35,0.15 86.25,-31.70,0.15 86.61,-32.05,0.15 86.97,-32.39,0.15 87.29,-32.68,0.15">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.40" width="9.45" shape="65.24,-5.36,0.15 65.50,-5.76,0.15 65.72,-6.12,0.15 65.99,-6.55,0.15 66.23,-6.94,0.15 66.46,-7.31,0.15 66.71,-7.74,0.15 66.97,-8.17,0.15 67.20,-8.56,0.15 67.43,-8.97,0.15 67.66,-9.38,0.15 67.90,-9.81,0.15 68.14,-10.23,0.15 68.36,-10.63,0.15 68.60,-11.07,0.15 68.82,-11.48,0.15 69.03,-11.88,0.15 69.25,-12.30,0.15 69.48,-12.75,0.15 69.69,-13.15,0.15 69.90,-13.58,0.15 70.14,-14.05,0.15 70.34,-14.45,0.15 70.53,-14.83,0.15 70.74,-15.29,0.15 70.97,-15.76,0.15 71.15,-16.15,0.15 71.34,-16.57,0.15 71.54,-17.01,0.15 73.69,-21.82,0.15 73.94,-22.35,0.15 74.16,-22.81,0.15 74.40,-23.33,0.15 74.67,-23.85,0.15 74.92,-24.34,0.15 75.20,-24.85,0.15 75.46,-25.32,0.15 75.73,-25.79,0.15 76.02,-26.28,0.15 76.31,-26.77,0.15 76.60,-27.24,0.15 76.92,-27.73,0.15 77.23,-28.20,0.15 77.53,-28.63,0.15 77.85,-29.11,0.15 78.19,-29.57,0.15 78.50,-29.99,0.15 78.84,-30.45,0.15 79.19,-30.91,0.15 79.56,-31.37,0.15 79.91,-31.78,0.15 80.27,-32.22,0.15 80.64,-32.64,0.15 81.00,-33.05,0.15 81.40,-33.49,0.15 81.76,-33.87,0.15 82.13,-34.26,0.15 82.55,-34.69,0.15 82.96,-35.09,0.15 83.34,-35.46,0.15 83.76,-35.86,0.15 84.12,-36.18,0.15"/>
    </edge>
    <edge id="e8r" from="j3" to="j4" priority="1" shape="35.56,2.86,0.18 35.07,2.76,0.18 34.58,2.66,0.18 34.09,2.55,0.18 32.23,2.14,0.18 31.75,2.03,0.18 31.12,1.90,0.18">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.26" width="4.01" shape="35.02,4.80,0.18 34.67,4.72,0.18 34.16,4.62,0.18 33.66,4.51,0.18 31.80,4.10,0.18 31.33,3.99,0.18 30.86,3.89,0.18"/>
    </edge>
    <edge id="e9r" from="j20" to="j5" priority="1" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 68.38,-1.52,0.15">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.96" width="8.41" shape="60.55,0.93,0.15 60.91,0.67,0.15 61.19,0.46,0.15 61.49,0.22,0.15 61.78,-0.03,0.15 62.06,-0.29,0.15 62.36,-0.56,0.15 62.64,-0.84,0.15 62.87,-1.09,0.15 63.12,-1.38,0.15 63.39,-1.69,0.15 63.59,-1.94,0.15 63.76,-2.20,0.15 64.02,-2.58,0.15"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="14.30,6.73 12.95,8.25 11.39,9.57 9.66,10.63 7.78,11.43 5.81,11.95">
        <lane id="ring0_1_0" index="0" speed="8.33" length="4.06" width="4.00" shape="12.07,9.00 11.39,9.57 9.66,10.63 8.61,11.08"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="5.81,11.95 3.81,12.16 1.79,12.08 -0.19,11.71 -2.09,11.05 -3.88,10.12 -5.51,8.94 -6.95,7.53 -8.17,5.93 -9.15,4.16">
        <lane id="ring1_2_0" index="0" speed="8.33" length="7.77" width="4.00" shape="3.97,12.14 3.81,12.16 1.79,12.08 -0.19,11.71 -2.09,11.05 -3.47,10.33"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-9.15,4.16 -9.94,1.98 -10.35,-0.30 -10.37,-2.62 -10.00,-4.91 -9.25,-7.10">
        <lane id="ring2_3_0" index="0" speed="8.33" length="6.35" width="4.00" shape="-9.72,2.59 -9.94,1.98 -10.35,-0.30 -10.37,-2.62 -10.20,-3.66"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-9.25,-7.10 -8.20,-9.04 -6.86,-10.79 -5.26,-12.31 -3.43,-13.54 -1.44,-14.47 0.69,-15.07">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-5.28,-12.30 -5.11,-12.41"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="0.69,-15.07 2.95,-15.32 5.23,-15.20 7.46,-14.70 9.57,-13.84 11.51,-12.64">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.10" width="4.00" shape="4.21,-15.25 4.31,-15.25"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="11.51,-12.64 13.29,-11.08 14.76,-9.24">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.30" width="4.00" shape="14.76,-9.24 14.94,-9.01"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="14.76,-9.24 15.81,-7.38 16.56,-5.39 16.98,-3.31 17.09,-1.18 16.86,0.93 16.31,2.99 15.45,4.94 14.30,6.73">
        <lane id="ring6_0_0" index="0" speed="8.33" length="6.96" width="4.00" shape="15.73,-7.53 15.81,-7.38 16.56,-5.39 16.98,-3.31 17.09,-1.18 17.05,-0.77"/>
    </edge>

    <junction id="j0" type="priority" x="7.66" y="-23.65" incLanes="e6r_0" intLanes=":j0_0_0" shape="13.71,-24.24 7.66,-24.36 7.55,-21.52 14.07,-21.15 14.01,-22.28 13.93,-22.67 13.84,-23.06 13.76,-23.54">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="6.85" y="-27.67" incLanes="e30_0" intLanes=":j1_0_0" shape="6.90,-27.53 12.60,-29.53 12.48,-29.85 6.80,-27.83">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="-6.04" y="20.44" z="0.16" incLanes="e27r_0" intLanes=":j10_0_0" shape="-1.49,21.03,0.16 -5.35,19.07,0.16 -6.70,21.75,0.16 -3.04,23.60,0.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="27.00" y="1.24" z="0.18" incLanes="e29r_0" intLanes=":j11_0_0" shape="27.37,5.31,0.18 27.76,1.31,0.18 26.63,1.18,0.18 26.24,1.14,0.18 25.86,1.12,0.18 25.39,1.10,0.18 24.76,1.08,0.18 24.50,5.39,0.18 25.54,5.34,0.18 25.90,5.29,0.18 26.26,5.25,0.18 26.70,5.25,0.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j12" type="priority" x="-12.86" y="-19.14" z="0.01" incLanes="e32_0" intLanes=":j12_0_0" shape="-13.82,-14.35,0.01 -9.86,-15.36,0.01 -14.73,-21.65,0.01 -18.21,-18.18,0.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="dead_end" x="81.78" y="20.46" z="0.15" incLanes="e36r_0" intLanes="" shape="81.78,20.46,0.15 83.83,15.36,0.15 81.78,20.46,0.15"/>
    <junction id="j14" type="priority" x="-5.01" y="18.39" z="0.16" incLanes="e38r_0" intLanes=":j14_0_0" shape="-0.00,18.66,0.16 -3.98,16.41,0.16 -5.33,19.03,0.16 -1.44,20.93,0.16 -0.94,20.07,0.16 -0.74,19.79,0.16 -0.53,19.50,0.16 -0.30,19.15,0.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="25.29" y="-1.82" z="0.15" incLanes="e13r_0" intLanes=":j15_0_0" shape="26.01,-1.67,0.15 26.89,-5.88,0.15 23.94,-6.60,0.15 23.11,-2.29,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j16" type="priority" x="31.41" y="-0.52" z="0.15" incLanes="e40r_0" intLanes=":j16_0_0" shape="32.87,-0.18,0.15 33.73,-4.17,0.15 30.85,-5.04,0.15 29.94,-0.84,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j17" type="dead_end" x="-4.17" y="-32.60" incLanes="" intLanes="" shape="-4.17,-32.60 -2.42,-38.38"/>
    <junction id="j18" type="priority" x="-13.00" y="31.58" z="0.16" incLanes="e2r_0 e0_0" intLanes=":j18_0_0 :j18_1_0" shape="-5.42,27.75,0.16 -14.59,23.82,0.16 -19.71,36.56,0.16 -11.85,39.78,0.16 -10.76,37.08,0.16 -9.95,35.07,0.16 -9.21,33.44,0.16 -8.34,31.89,0.16 -7.14,30.10,0.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j19" type="priority" x="-28.65" y="-31.19" z="0.01" incLanes="e35_0 e35_1" intLanes=":j19_0_0" shape="-23.65,-35.52,0.01 -20.42,-38.33,0.01 -27.68,-31.86,0.01 -23.69,-34.62,0.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j2" type="dead_end" x="87.29" y="-32.68" z="0.15" incLanes="e7r_0" intLanes="" shape="80.94,-39.68,0.15 87.29,-32.68,0.15"/>
    <junction id="j20" type="priority" x="49.50" y="6.62" z="0.16" incLanes="e36_0 e33r_0" intLanes=":j20_0_0 :j20_4_0 :j20_2_0 :j20_3_0" shape="59.38,16.63,0.16 63.21,7.09,0.16 62.02,6.32,0.16 61.85,5.88,0.16 61.95,5.41,0.16 62.32,4.90,0.16 62.98,4.36,0.16 58.13,-2.51,0.16 55.73,-1.24,0.16 52.90,-0.52,0.16 49.63,-0.35,0.16 45.93,-0.71,0.16 41.79,-1.62,0.16 37.23,-3.08,0.16 35.23,6.88,0.16 40.62,8.15,0.16 44.48,9.47,0.16 47.56,10.89,0.16 50.59,12.51,0.16 54.28,14.40,0.16">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="j3" type="priority" x="35.57" y="2.86" z="0.18" incLanes="e15r_0" intLanes=":j3_0_0" shape="34.92,6.82,0.18 35.71,2.89,0.18 35.42,2.83,0.18 34.62,6.76,0.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j4" type="priority" x="31.12" y="1.90" z="0.18" incLanes="e8r_0" intLanes=":j4_0_0" shape="30.45,5.86,0.18 31.26,1.93,0.18 30.98,1.87,0.18 30.15,5.79,0.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="68.38" y="-1.52" z="0.15" incLanes="e9r_0" intLanes=":j5_0_0" shape="69.21,-2.80,0.15 61.26,-7.91,0.15 60.90,-6.83,0.15 60.93,-6.40,0.15 60.95,-5.97,0.15 60.86,-5.50,0.15 60.53,-4.90,0.15 67.53,-0.25,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="dead_end" x="-22.55" y="52.75" z="0.15" incLanes="e0r_0" intLanes="" shape="-22.55,52.75,0.15 -17.93,54.64,0.15 -22.55,52.75,0.15"/>
    <junction id="j7" type="priority" x="-10.52" y="-20.48" incLanes="e16r_0" intLanes=":j7_0_0" shape="-8.89,-18.92 -6.05,-22.15 -7.88,-23.89 -10.95,-20.92">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-8.44" y="19.03" z="0.15" incLanes="e17_0" intLanes=":j8_0_0" shape="-8.37,18.89,0.15 -11.79,17.18,0.15 -11.93,17.47,0.15 -8.47,19.09,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-11.01" y="24.78" z="0.15" incLanes="e22r_0" intLanes=":j9_0_0" shape="-10.42,23.40,0.15 -13.93,21.91,0.15 -14.98,24.72,0.15 -11.60,26.16,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="14.30" y="6.73" incLanes="e25_0 ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="20.52,6.15 20.45,1.64 19.52,1.73 19.22,1.58 19.02,1.29 18.92,0.88 18.94,0.34 15.05,-1.94 14.68,1.59 14.07,3.23 13.18,4.79 12.01,6.26 10.56,7.65 13.58,10.34 15.91,8.41 16.79,7.80 17.73,7.29 18.91,6.78">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="5.81" y="11.95" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="9.13,13.03 8.09,9.12 6.55,9.80 5.99,10.00 5.41,10.12 4.70,10.17 3.76,10.15 4.18,14.13 -2.75,14.55 1.10,17.11 3.75,15.02 4.82,14.54 5.96,14.16 7.34,13.72">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-9.15" y="4.16" incLanes="ring1_2_0 e12r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-5.37,11.51 -1.49,9.11 -3.32,8.12 -4.66,7.26 -5.65,6.37 -6.41,5.29 -7.10,3.86 -7.84,1.91 -11.60,3.27 -10.58,6.35 -10.35,7.48 -10.28,8.63 -10.31,10.02 -10.43,11.94 -6.61,12.13 -6.43,11.42 -6.25,11.25 -6.02,11.21 -5.73,11.29">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-9.25" y="-7.10" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-3.06,-11.38 -6.85,-13.56 -7.76,-13.00 -8.17,-12.99 -8.56,-13.16 -8.92,-13.51 -9.25,-14.04 -13.14,-11.47 -12.07,-8.95 -11.85,-8.00 -11.79,-7.03 -11.89,-5.86 -12.12,-4.32 -8.28,-3.01 -7.31,-6.36 -6.53,-7.83 -5.57,-9.15 -4.41,-10.34">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="0.69" y="-15.07" incLanes="e10r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="4.43,-13.24 3.99,-17.27 1.26,-17.55 0.32,-17.82 -0.57,-18.24 -1.59,-18.86 -2.92,-19.70 -6.03,-16.61 -5.27,-15.78 -5.18,-15.38 -5.27,-14.98 -5.55,-14.59 -6.02,-14.21 -4.74,-10.05 -2.09,-11.95 -0.61,-12.59 0.96,-13.01 2.64,-13.23">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="11.51" y="-12.64" incLanes="e19r_0 ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="13.60,-7.48 16.29,-10.53 14.05,-18.60 7.50,-19.08 7.28,-17.98 6.98,-17.61 6.55,-17.36 6.00,-17.22 5.32,-17.20 3.11,-13.31">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="14.76" y="-9.24" incLanes="ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="13.99,-6.54 17.47,-8.51 20.56,-3.02 21.08,-7.61 18.39,-9.17 17.53,-9.85 16.72,-10.61 15.75,-11.54 14.41,-12.76 11.24,-10.22 12.54,-9.07 12.96,-8.61 13.30,-8.11 13.63,-7.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":j20_4_0" type="internal" x="57.67" y="12.28" z="0.15" incLanes=":j20_1_0 e33r_0" intLanes=":j20_2_0 :j20_3_0"/>

    <connection from="e0" to="e22r" fromLane="0" toLane="0" shape="-18.09,37.23,0.15 -17.30,35.29,0.15 -16.64,33.66,0.15 -16.51,33.34,0.15 -16.26,32.72,0.15 -15.70,31.33,0.15 -14.45,28.25,0.15 -13.88,26.86,0.15 -13.49,25.93,0.15 -12.91,24.55,0.15" via=":j18_1_0" dir="s" state="M"/>
    <connection from="e10r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e12r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="s" state="m" visibility="9.00"/>
    <connection from="e13r" to="e40r" fromLane="0" toLane="0" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e15r" to="e8r" fromLane="0" toLane="0" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e10r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e17" to="e12r" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e19r" to="ring5_6" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e22r" to="e17" fromLane="0" toLane="0" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e25" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e27r" to="e2r" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e29r" to="e25" fromLane="0" toLane="0" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e0r" fromLane="0" toLane="0" shape="-7.90,27.64,0.16 -9.66,29.97,0.16 -9.93,30.34,0.15 -10.20,30.72,0.15 -10.45,31.10,0.15 -10.70,31.48,0.15 -10.94,31.86,0.15 -11.18,32.25,0.15 -11.41,32.65,0.15 -11.63,33.05,0.15 -11.84,33.45,0.15 -12.05,33.85,0.15 -12.25,34.26,0.15 -12.44,34.67,0.15 -12.63,35.08,0.15 -12.81,35.49,0.15 -12.99,35.92,0.15 -13.11,36.21,0.15 -13.38,36.89,0.15 -14.17,38.84,0.15" via=":j18_0_0" dir="s" state="M"/>
    <connection from="e30" to="e6r" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e32" to="e35" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e33r" to="e9r" fromLane="0" toLane="0" shape="37.42,-0.94,0.15 37.91,-0.76,0.15 38.41,-0.57,0.15 38.90,-0.38,0.15 39.40,-0.17,0.15 39.89,0.04,0.15 40.38,0.26,0.15 40.87,0.49,0.15 41.35,0.72,0.15 41.83,0.96,0.15 42.30,1.21,0.15 42.78,1.46,0.15 43.21,1.68,0.15 43.64,1.90,0.15 44.07,2.12,0.15 44.50,2.33,0.15 44.94,2.54,0.15 45.37,2.74,0.15 45.81,2.94,0.15 46.25,3.14,0.15 46.68,3.34,0.15 47.12,3.54,0.15 47.56,3.73,0.15 48.15,3.98,0.15 48.32,4.63,0.15 47.85,7.05,0.15 48.33,7.22,0.15 48.81,7.38,0.15 49.31,7.52,0.15 49.80,7.63,0.15 50.30,7.74,0.15 50.80,7.82,0.15 51.31,7.88,0.15 51.82,7.93,0.15 52.33,7.95,0.15 52.84,7.96,0.15 53.35,7.95,0.15 53.86,7.92,0.15 54.36,7.87,0.15 54.87,7.81,0.15 55.37,7.72,0.15 55.87,7.62,0.15 56.36,7.50,0.15 56.64,7.42,0.15 57.94,7.05,0.15 58.42,6.90,0.15 58.90,6.74,0.15 59.38,6.56,0.15 59.85,6.37,0.15 60.32,6.17,0.15 60.78,5.96,0.15 61.23,5.73,0.15 61.68,5.49,0.15 62.12,5.23,0.15 62.55,4.97,0.15 62.97,4.69,0.15 63.14,4.58,0.15" via=":j20_2_0" dir="r" state="M"/>
    <connection from="e33r" to="e36r" fromLane="0" toLane="0" shape="37.42,-0.94,0.15 37.91,-0.76,0.15 38.41,-0.57,0.15 38.90,-0.38,0.15 39.40,-0.17,0.15 39.89,0.04,0.15 40.38,0.26,0.15 40.87,0.49,0.15 41.35,0.72,0.15 41.83,0.96,0.15 42.30,1.21,0.15 42.78,1.46,0.15 43.21,1.68,0.15 43.64,1.90,0.15 44.07,2.12,0.15 44.50,2.33,0.15 44.94,2.54,0.15 45.37,2.74,0.15 45.81,2.94,0.15 46.24,3.14,0.15 46.68,3.34,0.15 47.12,3.54,0.15 47.56,3.73,0.15 48.01,3.92,0.15 48.15,3.99,0.15 48.44,4.11,0.15 48.89,4.30,0.15 49.33,4.48,0.15 49.77,4.66,0.15 50.22,4.84,0.15 50.66,5.02,0.15 51.11,5.20,0.15 51.50,5.36,0.15 52.01,5.56,0.15 58.42,8.12,0.15 62.18,9.63,0.15" via=":j20_3_0" dir="s" state="M"/>
    <connection from="e35" to="e16r" fromLane="1" toLane="0" via=":j19_0_0" dir="t" state="M"/>
    <connection from="e36" to="e15r" fromLane="0" toLane="0" shape="60.26,14.41,0.15 56.50,12.90,0.15 50.10,10.33,0.15 49.20,9.97,0.15 48.28,9.59,0.15 46.90,9.01,0.15 45.98,8.62,0.15 45.07,8.23,0.15 44.29,7.91,0.15 43.69,7.65,0.16 42.43,7.11,0.16 41.99,6.93,0.17 41.55,6.75,0.17 41.10,6.58,0.17 40.66,6.41,0.17 40.21,6.24,0.17 39.76,6.08,0.17 39.30,5.93,0.17 38.85,5.78,0.18 38.39,5.64,0.18 37.93,5.50,0.18 37.47,5.37,0.18 37.01,5.25,0.18 36.54,5.13,0.18 36.08,5.02,0.18 35.60,4.92,0.18" via=":j20_0_0" dir="s" state="M"/>
    <connection from="e36" to="e9r" fromLane="0" toLane="0" shape="60.12,14.34,0.15 59.62,14.10,0.15 58.86,13.61,0.15 58.13,12.92,0.15 57.54,12.10,0.15 57.09,11.16,0.15 56.83,10.14,0.15 56.76,9.06,0.15 56.90,8.06,0.15 57.03,6.81,0.15 57.10,6.50,0.15 57.24,5.85,0.15 57.46,5.13,0.15 57.73,4.43,0.15 58.07,3.75,0.15 58.46,3.10,0.15 58.91,2.48,0.15 59.42,1.90,0.15 59.98,1.37,0.15 60.48,0.98,0.15" via=":j20_1_0" dir="l" state="m"/>
    <connection from="e38r" to="e27r" fromLane="0" toLane="0" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e40r" to="e33r" fromLane="0" toLane="0" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e6r" to="e19r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e8r" to="e29r" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e9r" to="e7r" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e38r" fromLane="0" toLane="0" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e32" fromLane="0" toLane="0" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="e13r" fromLane="0" toLane="0" via=":ring6_0_0" dir="r" state="M"/>
    <connection from="ring5_6" to="ring6_0" fromLane="0" toLane="0" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e19r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_0" to="e6r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e40r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e33r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j18_0" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j18_1" to="e22r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j19_0" to="e16r" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":j20_0" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_1" to="e9r" fromLane="0" toLane="0" via=":j20_4_0" dir="l" state="m"/>
    <connection from=":j20_4" to="e9r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j20_2" to="e9r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j20_3" to="e36r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_0" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e29r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e7r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e10r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e38r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring3_0" to="e32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="ring5_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="e13r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0"/>

</net>
