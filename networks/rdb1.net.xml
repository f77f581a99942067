<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T19:35:45.014847+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rdb1.nod.xml"/>
        <edge-files value="rdb1.edg.xml"/>
        <connection-files value="rdb1.con.xml"/>
    </input>

    <output>
        <output-file value="rdb1.net.xml"/>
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
        <junctions.internal-link-detail value="20"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" junctionLinkDetail="20" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-24.96,-36.90,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.72" length="3.66" width="3.75" shape="10.68,-24.32 10.81,-20.66"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.83" length="1.37" width="3.75" shape="23.59,-4.46 24.91,-4.10"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.75" shape="30.59,-2.91 30.63,-2.76"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.98" length="13.77" width="3.75" shape="-7.38,26.92 -7.68,27.31 -7.98,27.70 -8.28,28.09 -8.58,28.49 -8.87,28.88 -9.16,29.28 -9.45,29.68 -9.73,30.08 -10.01,30.49 -10.28,30.90 -10.55,31.31 -10.81,31.72 -11.06,32.14 -11.31,32.57 -11.55,32.99 -11.78,33.43 -12.00,33.86 -12.22,34.30 -12.43,34.75 -12.64,35.19 -12.84,35.64 -13.03,36.09 -13.23,36.54 -13.42,37.00 -13.60,37.45 -13.79,37.91 -13.98,38.37 -14.16,38.83"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.70" width="3.75" shape="-18.09,37.23 -17.91,36.77 -17.72,36.32 -17.54,35.86 -17.35,35.41 -17.17,34.95 -16.99,34.50 -16.81,34.05 -16.62,33.59 -16.44,33.14 -16.26,32.69 -16.08,32.23 -15.90,31.78 -15.71,31.33 -15.53,30.88 -15.35,30.42 -15.17,29.97 -14.99,29.52 -14.80,29.06 -14.62,28.61 -14.44,28.16 -14.26,27.71 -14.08,27.25 -13.90,26.80 -13.72,26.34 -13.53,25.89 -13.35,25.43 -13.17,24.98 -12.98,24.52"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.32" length="26.42" width="3.75" shape="60.27,14.41 59.81,14.22 59.34,14.04 58.88,13.85 58.42,13.66 57.96,13.48 57.49,13.29 57.03,13.11 56.57,12.92 56.11,12.73 55.64,12.55 55.18,12.36 54.72,12.17 54.26,11.99 53.79,11.80 53.33,11.61 52.87,11.43 52.41,11.24 51.94,11.05 51.48,10.87 51.02,10.68 50.56,10.49 50.10,10.30 49.64,10.11 49.17,9.92 48.71,9.73 48.25,9.54 47.79,9.35 47.33,9.16 46.87,8.97 46.41,8.77 45.95,8.58 45.50,8.38 45.04,8.19 44.58,7.99 44.12,7.80 43.66,7.61 43.20,7.41 42.74,7.22 42.28,7.04 41.81,6.85 41.35,6.67 40.88,6.50 40.42,6.32 39.95,6.16 39.48,5.99 39.00,5.84 38.53,5.69 38.05,5.54 37.57,5.41 37.09,5.28 36.61,5.15 36.13,5.03 35.64,4.92"/>
    </edge>
    <edge id=":j16_1" function="internal">
        <lane id=":j16_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="4.83" width="3.75" shape="60.27,14.41 59.86,14.15 59.46,13.88 59.08,13.59 58.73,13.27 58.40,12.94 58.10,12.58 57.83,12.20 57.59,11.80 57.40,11.38 57.24,10.94 57.21,10.83"/>
    </edge>
    <edge id=":j16_4" function="internal">
        <lane id=":j16_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="11.02" width="3.75" shape="57.21,10.83 57.11,10.49 57.01,10.02 56.94,9.55 56.91,9.07 56.90,8.59 56.91,8.11 56.96,7.62 57.03,7.14 57.12,6.66 57.23,6.19 57.37,5.72 57.52,5.26 57.69,4.80 57.88,4.36 58.10,3.93 58.33,3.51 58.59,3.10 58.88,2.71 59.18,2.33 59.50,1.96 59.84,1.61 60.19,1.26 60.55,0.93"/>
    </edge>
    <edge id=":j16_2" function="internal">
        <lane id=":j16_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="29.24" width="3.75" shape="36.79,-1.07 37.27,-0.89 37.73,-0.72 38.19,-0.55 38.65,-0.37 39.11,-0.19 39.57,0.00 40.02,0.18 40.47,0.38 40.92,0.59 41.36,0.79 41.81,1.01 42.25,1.22 42.69,1.43 43.13,1.65 43.58,1.86 44.02,2.08 44.46,2.29 44.90,2.51 45.34,2.73 45.76,2.97 46.17,3.22 46.58,3.48 46.98,3.75 47.37,4.03 47.75,4.33 48.12,4.63 48.48,4.95 48.84,5.28 49.19,5.62 49.53,5.95 49.89,6.26 50.26,6.55 50.64,6.80 51.04,7.02 51.45,7.22 51.87,7.37 52.30,7.50 52.74,7.59 53.19,7.64 53.66,7.65 54.11,7.59 54.56,7.48 54.99,7.33 55.40,7.15 55.79,6.93 56.17,6.68 56.53,6.40 56.86,6.09 57.18,5.76 57.48,5.39 57.77,5.00 58.03,4.59 58.29,4.16 58.54,3.73 58.79,3.30 59.06,2.88 59.33,2.47 59.62,2.07 59.92,1.68 60.23,1.30 60.55,0.93"/>
    </edge>
    <edge id=":j16_3" function="internal">
        <lane id=":j16_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.36" length="27.57" width="3.75" shape="36.79,-1.07 37.27,-0.89 37.74,-0.71 38.20,-0.54 38.66,-0.36 39.11,-0.18 39.57,0.01 40.02,0.20 40.47,0.40 40.91,0.60 41.36,0.81 41.80,1.02 42.24,1.24 42.69,1.45 43.13,1.67 43.57,1.88 44.01,2.10 44.45,2.31 44.90,2.53 45.34,2.74 45.78,2.95 46.23,3.15 46.68,3.35 47.13,3.55 47.58,3.75 48.03,3.94 48.48,4.14 48.94,4.33 49.39,4.52 49.84,4.70 50.30,4.89 50.75,5.08 51.21,5.26 51.67,5.44 52.12,5.63 52.58,5.81 53.04,5.99 53.49,6.17 53.95,6.35 54.41,6.53 54.86,6.72 55.32,6.90 55.78,7.08 56.23,7.26 56.69,7.44 57.15,7.63 57.60,7.81 58.06,7.99 58.52,8.17 58.97,8.35 59.43,8.54 59.89,8.72 60.34,8.90 60.80,9.09 61.26,9.27 61.72,9.46 62.18,9.64"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.59" width="3.75" shape="64.79,-3.70 64.50,-4.22"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.56" length="4.56" width="3.75" shape="-10.11,-23.16 -9.89,-22.90 -9.69,-22.67 -9.50,-22.46 -9.34,-22.27 -9.19,-22.10 -9.05,-21.94 -8.91,-21.79 -8.78,-21.65 -8.65,-21.52 -8.53,-21.40 -8.39,-21.27 -8.26,-21.14 -8.11,-21.01 -7.95,-20.87 -7.77,-20.73 -7.57,-20.57 -7.36,-20.39 -7.12,-20.20 -6.85,-19.99"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.17" width="3.75" shape="-10.18,18.24 -10.11,18.09"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="2.32" width="3.75" shape="27.26,3.28 27.09,3.27 26.93,3.26 26.79,3.25 26.66,3.24 26.54,3.24 26.44,3.23 26.34,3.23 26.24,3.23 26.15,3.24 26.06,3.24 25.96,3.24 25.87,3.25 25.77,3.25 25.66,3.26 25.54,3.26 25.41,3.27 25.27,3.27 25.11,3.28 24.94,3.28"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.84" length="13.09" width="3.75" shape="-10.47,-10.54 -10.77,-11.24 -11.07,-11.88 -11.37,-12.48 -11.66,-13.03 -11.96,-13.56 -12.27,-14.06 -12.58,-14.53 -12.90,-15.00 -13.23,-15.47 -13.57,-15.93 -13.93,-16.41 -14.31,-16.90 -14.71,-17.42 -15.13,-17.97 -15.57,-18.56 -16.05,-19.19 -16.55,-19.88 -17.08,-20.63 -17.64,-21.44"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.34" length="3.72" width="3.75" shape="-2.34,18.15 -2.52,18.36 -2.67,18.56 -2.81,18.74 -2.93,18.90 -3.04,19.05 -3.14,19.20 -3.22,19.33 -3.30,19.47 -3.37,19.60 -3.43,19.73 -3.50,19.86 -3.57,20.00 -3.63,20.15 -3.70,20.31 -3.78,20.48 -3.87,20.67 -3.97,20.88 -4.08,21.10 -4.20,21.35"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.53" length="9.35" width="3.75" shape="21.06,3.81 20.40,3.98 19.79,4.12 19.23,4.25 18.72,4.37 18.24,4.48 17.81,4.59 17.40,4.70 17.02,4.81 16.66,4.94 16.31,5.09 15.97,5.25 15.64,5.45 15.30,5.67 14.96,5.93 14.60,6.23 14.23,6.57 13.83,6.97 13.41,7.42 12.95,7.92"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="6.09" length="9.38" width="3.75" shape="16.78,-0.44 16.73,0.05 16.66,0.54 16.58,1.03 16.48,1.51 16.35,1.99 16.22,2.46 16.06,2.93 15.89,3.39 15.70,3.85 15.49,4.30 15.27,4.74 15.03,5.17 14.78,5.60 14.51,6.01 14.23,6.42 13.93,6.81 13.62,7.19 13.29,7.56 12.95,7.92"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.52" length="7.14" width="3.75" shape="4.03,12.06 3.53,12.18 3.09,12.31 2.70,12.45 2.37,12.61 2.08,12.78 1.82,12.96 1.59,13.16 1.39,13.37 1.20,13.59 1.02,13.83 0.86,14.09 0.68,14.36 0.51,14.65 0.32,14.95 0.11,15.27 -0.13,15.60 -0.40,15.95 -0.70,16.32 -1.05,16.71"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="4.98" length="5.10" width="3.75" shape="4.03,12.06 3.57,12.07 3.10,12.06 2.64,12.04 2.17,12.00 1.71,11.94 1.26,11.87 0.80,11.79 0.35,11.69 -0.10,11.57 -0.54,11.44 -0.98,11.29"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="6.23" length="11.85" width="3.75" shape="-1.16,11.20 -1.62,11.02 -2.08,10.83 -2.53,10.62 -2.97,10.39 -3.40,10.15 -3.82,9.90 -4.23,9.62 -4.64,9.34 -5.03,9.03 -5.41,8.72 -5.78,8.39 -6.13,8.05 -6.47,7.69 -6.80,7.32 -7.12,6.94 -7.42,6.55 -7.71,6.15 -7.98,5.74 -8.24,5.32 -8.48,4.89 -8.70,4.45 -8.91,4.00 -9.10,3.55 -9.28,3.09"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.98" length="9.34" width="3.75" shape="-8.66,12.25 -8.63,11.56 -8.58,10.94 -8.53,10.37 -8.48,9.85 -8.42,9.37 -8.37,8.92 -8.33,8.51 -8.29,8.11 -8.26,7.73 -8.25,7.36 -8.25,6.98 -8.28,6.60 -8.33,6.20 -8.40,5.78 -8.51,5.33 -8.64,4.84 -8.82,4.31 -9.03,3.73 -9.28,3.09"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.30" length="5.77" width="3.75" shape="-9.83,-4.73 -9.79,-5.15 -9.74,-5.54 -9.70,-5.89 -9.67,-6.21 -9.64,-6.50 -9.61,-6.77 -9.59,-7.03 -9.58,-7.27 -9.59,-7.50 -9.60,-7.73 -9.62,-7.97 -9.66,-8.20 -9.71,-8.45 -9.78,-8.71 -9.86,-8.98 -9.96,-9.28 -10.08,-9.61 -10.23,-9.96 -10.39,-10.36"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="4.50" length="6.11" width="3.75" shape="-9.83,-4.73 -9.72,-5.18 -9.59,-5.64 -9.45,-6.08 -9.29,-6.52 -9.12,-6.96 -8.93,-7.39 -8.73,-7.81 -8.52,-8.23 -8.28,-8.64 -8.04,-9.04 -7.78,-9.43 -7.51,-9.82 -7.22,-10.19"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.25" length="10.01" width="3.75" shape="-5.24,-18.77 -4.65,-18.34 -4.12,-17.94 -3.63,-17.56 -3.19,-17.20 -2.78,-16.87 -2.39,-16.57 -2.02,-16.29 -1.67,-16.04 -1.31,-15.82 -0.96,-15.62 -0.59,-15.45 -0.20,-15.30 0.21,-15.18 0.65,-15.09 1.14,-15.03 1.67,-14.99 2.26,-14.98 2.91,-15.00 3.63,-15.04"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="5.74" length="12.08" width="3.75" shape="-7.06,-10.32 -6.74,-10.68 -6.40,-11.03 -6.05,-11.37 -5.70,-11.70 -5.33,-12.01 -4.94,-12.31 -4.55,-12.59 -4.15,-12.86 -3.74,-13.12 -3.32,-13.36 -2.89,-13.59 -2.46,-13.80 -2.02,-13.99 -1.57,-14.17 -1.11,-14.34 -0.65,-14.48 -0.19,-14.61 0.28,-14.72 0.75,-14.82 1.23,-14.90 1.71,-14.96 2.19,-15.01 2.67,-15.04 3.15,-15.05 3.63,-15.04"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.50" length="8.78" width="3.75" shape="10.83,-19.33 10.84,-18.69 10.85,-18.10 10.85,-17.57 10.86,-17.08 10.88,-16.63 10.90,-16.21 10.93,-15.82 10.98,-15.45 11.04,-15.10 11.11,-14.75 11.21,-14.41 11.34,-14.07 11.49,-13.72 11.67,-13.35 11.88,-12.97 12.12,-12.55 12.41,-12.11 12.73,-11.63 13.10,-11.10"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="4.16" length="8.05" width="3.75" shape="6.04,-14.72 6.50,-14.63 6.96,-14.52 7.41,-14.40 7.87,-14.26 8.31,-14.11 8.75,-13.94 9.19,-13.75 9.62,-13.55 10.04,-13.34 10.45,-13.11 10.86,-12.86 11.26,-12.60 11.64,-12.33 12.02,-12.04 12.39,-11.74 12.75,-11.43 13.10,-11.10"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.64" length="9.48" width="3.75" shape="13.67,-10.29 14.08,-9.73 14.46,-9.23 14.81,-8.79 15.15,-8.41 15.48,-8.07 15.80,-7.78 16.12,-7.52 16.44,-7.29 16.76,-7.09 17.10,-6.91 17.45,-6.74 17.82,-6.58 18.22,-6.42 18.64,-6.26 19.11,-6.09 19.60,-5.90 20.15,-5.70 20.74,-5.46 21.39,-5.20"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="6.24" length="9.51" width="3.75" shape="13.67,-10.29 13.97,-9.92 14.26,-9.54 14.53,-9.15 14.79,-8.75 15.03,-8.34 15.26,-7.92 15.47,-7.50 15.67,-7.07 15.86,-6.63 16.03,-6.18 16.18,-5.73 16.32,-5.28 16.44,-4.82 16.54,-4.35 16.63,-3.88 16.70,-3.41 16.76,-2.94 16.79,-2.47 16.82,-1.99 16.82,-1.52"/>
    </edge>

    <edge id="e0" from="j3" to="j13" priority="1" shape="-22.55,52.75,0.15 -16.47,37.89,0.15">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="3.50" shape="-24.17,52.09,0.15 -18.09,37.22,0.15"/>
    </edge>
    <edge id="e0r" from="j13" to="j3" priority="1" shape="-16.47,37.89,0.15 -22.55,52.75,0.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="3.75" customShape="1" shape="-14.16,38.83 -20.24,53.69"/>
    </edge>
    <edge id="e10r" from="j4" to="ring4" priority="1" spreadType="center" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -4.94,-18.56 -4.55,-18.29 -4.16,-18.03 -3.78,-17.77 -3.41,-17.49 -3.06,-17.20 -2.72,-16.91 -2.39,-16.60 -2.08,-16.27 -1.78,-15.94 -1.50,-15.58 -1.24,-15.21 -0.99,-14.82 -0.75,-14.42">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.02" width="3.75" customShape="1" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -5.24,-18.77"/>
    </edge>
    <edge id="e12r" from="j5" to="ring2" priority="1" spreadType="center" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.65,11.93 -8.63,11.44 -8.61,10.95 -8.58,10.47 -8.54,9.99 -8.48,9.52 -8.41,9.06 -8.32,8.59 -8.21,8.14 -8.08,7.69 -7.94,7.24 -7.77,6.80 -7.57,6.36">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.04" width="3.75" customShape="1" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.66,12.25"/>
    </edge>
    <edge id="e13r" from="ring6" to="j10" priority="1" spreadType="center" shape="15.85,-6.70 16.32,-6.69 16.78,-6.65 17.23,-6.59 17.68,-6.51 18.12,-6.41 18.55,-6.29 18.98,-6.16 19.41,-6.02 19.84,-5.86 20.27,-5.68 20.69,-5.50 21.12,-5.31 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.80,-4.40 24.27,-4.28">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.33" width="3.75" customShape="1" shape="21.39,-5.20 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.59,-4.46"/>
    </edge>
    <edge id="e15r" from="j16" to="j6" priority="1" shape="36.02,2.95 35.56,2.86 35.07,2.76 34.58,2.66 34.09,2.55 32.23,2.14 31.75,2.03 31.12,1.90 30.36,1.74 29.87,1.65 29.20,1.53 28.71,1.44 28.21,1.37 27.72,1.31 27.00,1.24">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.54" width="3.75" customShape="1" shape="35.64,4.92 35.17,4.83 34.67,4.72 34.16,4.62 33.66,4.51 31.80,4.10 31.33,3.99 30.71,3.86 29.97,3.71 29.51,3.62 28.84,3.50 28.39,3.42 27.95,3.36 27.51,3.30 27.26,3.28"/>
    </edge>
    <edge id="e16r" from="j14" to="j4" priority="1" spreadType="center" shape="-22.01,-36.90 -10.11,-23.16">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.18" width="3.75" customShape="1" shape="-22.01,-36.90 -10.11,-23.16"/>
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" spreadType="center" shape="10.84,-22.03 10.83,-21.55 10.82,-21.06 10.81,-20.58 10.81,-20.10 10.82,-19.62 10.83,-19.15 10.85,-18.68 10.88,-18.20 10.90,-17.73 10.91,-17.26 10.90,-16.80 10.88,-16.34 10.85,-15.88 10.80,-15.42 10.73,-14.96 10.65,-14.51 10.54,-14.05 10.42,-13.60 10.28,-13.15">
        <lane id="e19r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.33" width="3.75" customShape="1" shape="10.81,-20.66 10.81,-20.10 10.82,-19.62 10.83,-19.33"/>
    </edge>
    <edge id="e22r" from="j13" to="j5" priority="1" shape="-11.22,25.27 -11.01,24.78 -10.76,24.19 -10.36,23.27 -9.95,22.36 -9.69,21.77 -9.28,20.86 -8.87,19.95 -8.45,19.05">
        <lane id="e22r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.88" width="3.75" customShape="1" shape="-12.98,24.52 -12.77,24.03 -12.51,23.43 -12.11,22.50 -11.69,21.58 -11.43,20.99 -11.02,20.08 -10.61,19.15 -10.18,18.24"/>
    </edge>
    <edge id="e25" from="j6" to="ring0" priority="1" spreadType="center" shape="25.39,3.27 24.90,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.04,3.82 20.57,3.96 20.10,4.09 19.64,4.21 19.17,4.32 18.71,4.41 18.24,4.49 17.77,4.55 17.31,4.59 16.84,4.61 16.36,4.61 15.89,4.59 15.41,4.54">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.93" width="3.75" customShape="1" shape="24.94,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.06,3.81"/>
    </edge>
    <edge id="e27r" from="j9" to="j13" priority="1" shape="-5.01,18.39 -5.23,18.84 -5.46,19.29 -6.01,20.37 -7.77,23.85 -8.01,24.29 -8.28,24.71 -8.47,24.97 -8.77,25.37 -9.09,25.76 -9.53,26.30">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.43" width="3.75" customShape="1" shape="-4.20,21.35 -5.94,24.78 -6.24,25.34 -6.58,25.86 -6.82,26.19 -7.15,26.64 -7.38,26.92"/>
    </edge>
    <edge id="e30" from="j12" to="j0" priority="1" shape="-4.17,-32.60 1.74,-30.81 2.21,-30.67 2.69,-30.51 3.16,-30.36 3.63,-30.19 4.10,-30.02 4.57,-29.85 5.53,-29.48 5.90,-29.27 6.25,-28.93 6.49,-28.55 6.70,-28.10 6.85,-27.67 7.24,-26.56 7.40,-26.08 7.51,-25.60 7.60,-25.11 7.65,-24.61 7.67,-24.11 7.66,-23.66">
        <lane id="e30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.84" width="3.75" customShape="1" shape="-3.29,-35.49 2.61,-33.70 3.12,-33.55 3.63,-33.38 4.13,-33.22 4.66,-33.03 5.13,-32.86 5.64,-32.68 6.74,-32.25 7.73,-31.71 8.61,-30.85 9.14,-29.99 9.50,-29.24 9.70,-28.67 10.09,-27.55 10.31,-26.90 10.47,-26.21 10.59,-25.53 10.66,-24.82 10.68,-24.32"/>
    </edge>
    <edge id="e32" from="ring3" to="j7" priority="1" spreadType="center" shape="-8.41,-8.16 -8.75,-8.50 -9.06,-8.85 -9.37,-9.22 -9.65,-9.59 -9.92,-9.98 -10.18,-10.38 -10.43,-10.78 -10.66,-11.19 -10.89,-11.62 -11.09,-12.06 -11.28,-12.51 -11.46,-12.96 -11.64,-13.41 -11.82,-13.87 -12.00,-14.32 -12.18,-14.78">
        <lane id="e32_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.75" customShape="1" shape="-10.39,-10.36 -10.47,-10.54"/>
    </edge>
    <edge id="e33r" from="j11" to="j16" priority="1" shape="31.41,-0.52,0.15 32.02,-0.39,0.15 32.50,-0.27,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.61,1.05,0.15">
        <lane id="e33r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.42" width="3.75" customShape="1" shape="30.63,-2.76 33.48,-2.13 34.04,-1.97 34.52,-1.83 35.04,-1.68 35.55,-1.50 36.05,-1.34 36.55,-1.16 36.81,-1.06"/>
    </edge>
    <edge id="e35" from="j7" to="j15" priority="1" spreadType="center" shape="-14.39,-18.80 -14.73,-19.34 -24.96,-34.28">
        <lane id="e35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.69" width="3.75" customShape="1" shape="-17.64,-21.44 -25.95,-33.60"/>
        <lane id="e35_1" index="1" allow="emergency authority" speed="13.89" length="14.69" width="0.22" customShape="1" shape="-16.04,-22.63 -24.32,-34.72"/>
    </edge>
    <edge id="e36" from="j8" to="j16" priority="1" shape="81.78,20.46,0.15 61.16,12.19,0.15">
        <lane id="e36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="3.75" customShape="1" shape="80.89,22.68 60.27,14.41"/>
    </edge>
    <edge id="e36r" from="j16" to="j8" priority="1" shape="61.16,12.19,0.15 81.78,20.46,0.15">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="3.75" customShape="1" shape="62.18,9.64 82.80,17.91"/>
    </edge>
    <edge id="e38r" from="ring1" to="j9" priority="1" spreadType="center" shape="2.64,11.92 2.44,12.35 2.23,12.77 1.99,13.17 1.75,13.56 1.48,13.94 1.20,14.31 0.91,14.67 0.61,15.02 0.30,15.37 -0.03,15.71 -0.36,16.04 -0.71,16.37 -1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15">
        <lane id="e38r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.94" width="3.75" customShape="1" shape="-1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15"/>
    </edge>
    <edge id="e40r" from="j10" to="j11" priority="1" shape="25.29,-1.82,0.15 26.78,-1.51,0.15 29.84,-0.86,0.15 31.41,-0.52,0.15">
        <lane id="e40r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.81" width="3.75" customShape="1" shape="24.91,-4.10 27.22,-3.61 30.29,-2.96 30.59,-2.91"/>
    </edge>
    <edge id="e7r" from="j2" to="j1" priority="1" shape="68.38,-1.52,0.15 68.65,-1.94,0.15 68.93,-2.36,0.15 69.20,-2.78,0.15 69.47,-3.20,0.15 69.73,-3.62,0.15 70.00,-4.05,0.15 70.26,-4.47,0.15 70.52,-4.90,0.15 70.77,-5.33,0.15 71.03,-5.76,0.15 71.28,-6.19,0.15 71.53,-6.62,0.15 71.78,-7.06,0.15 72.02,-7.49,0.15 72.27,-7.93,0.15 72.51,-8.37,0.15 72.75,-8.81,0.15 72.99,-9.25,0.15 73.22,-9.69,0.15 73.45,-10.13,0.15 73.68,-10.58,0.15 73.91,-11.02,0.15 74.13,-11.47,0.15 74.36,-11.92,0.15 74.58,-12.36,0.15 74.80,-12.81,0.15 75.01,-13.27,0.15 75.23,-13.72,0.15 75.44,-14.17,0.15 75.65,-14.63,0.15 75.85,-15.08,0.15 78.00,-19.88,0.15 78.21,-20.33,0.15 78.43,-20.79,0.15 78.64,-21.24,0.15 78.87,-21.68,0.15 79.10,-22.13,0.15 79.34,-22.57,0.15 79.58,-23.00,0.15 79.83,-23.44,0.15 80.08,-23.87,0.15 80.34,-24.30,0.15 80.60,-24.72,0.15 80.87,-25.14,0.15 81.15,-25.56,0.15 81.43,-25.97,0.15 81.71,-26.38,0.15 82.01,-26.79,0.15 82.30,-27.19,0.15 82.60,-27.59,0.15 82.91,-27.99,0.15 83.22,-28.38,0.15 83.54,-28.76,0.15 83.86,-29.15,0.15 84.19,-29.52,0.15 84.52,-29.90,0.15 84.86,-30.27,0.15 85.20,-30.63,0.15 85.54,-30.99,0.15 85.89,-31.35,0.15 86.25,-31.70,0.15 86.61,-32.05,0.15 86.97,-32.39,0.15 87.29,-32.68,0.15">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.80" width="3.75" customShape="1" shape="64.50,-4.22 65.50,-5.76 65.72,-6.12 65.99,-6.55 66.23,-6.94 66.46,-7.31 66.71,-7.74 66.97,-8.17 67.20,-8.56 67.43,-8.97 67.66,-9.38 67.90,-9.81 68.14,-10.23 68.36,-10.63 68.60,-11.07 68.82,-11.48 69.03,-11.88 69.25,-12.30 69.48,-12.75 69.69,-13.15 69.90,-13.58 70.14,-14.05 70.34,-14.45 70.53,-14.83 70.74,-15.29 70.97,-15.76 71.15,-16.15 71.34,-16.57 71.54,-17.01 73.69,-21.82 73.94,-22.35 74.16,-22.81 74.40,-23.33 74.67,-23.85 74.92,-24.34 75.20,-24.85 75.46,-25.32 75.73,-25.79 76.02,-26.28 76.31,-26.77 76.60,-27.24 76.92,-27.73 77.23,-28.20 77.53,-28.63 77.85,-29.11 78.19,-29.57 78.50,-29.99 78.84,-30.45 79.19,-30.91 79.56,-31.37 79.91,-31.78 80.27,-32.22 80.64,-32.64 81.00,-33.05 81.40,-33.49 81.76,-33.87 82.13,-34.26 82.55,-34.69 82.96,-35.09 83.34,-35.46 83.76,-35.86 84.15,-36.21"/>
    </edge>
    <edge id="e9r" from="j16" to="j2" priority="1" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 67.53,-0.24,0.15 68.38,-1.52,0.15">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.32" width="3.75" customShape="1" shape="60.55,0.93 60.91,0.67 61.19,0.46 61.49,0.22 61.78,-0.03 62.06,-0.29 62.36,-0.56 62.64,-0.84 62.87,-1.09 63.12,-1.38 63.39,-1.69 63.59,-1.94 63.76,-2.20 64.79,-3.70"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="15.41,4.54 14.24,6.44 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.87,11.86 2.64,11.92">
        <lane id="ring0_1_0" index="0" speed="8.33" length="10.03" width="3.75" customShape="1" shape="12.95,7.92 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.03,12.06"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="2.64,11.92 0.66,11.67 -1.27,11.12 -3.09,10.30 -4.78,9.21 -6.28,7.89 -7.57,6.36">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="-0.98,11.29 -1.16,11.20"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-7.57,6.36 -8.71,4.49 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.90,-4.05 -9.33,-6.16 -8.41,-8.16">
        <lane id="ring2_3_0" index="0" speed="8.33" length="7.94" width="3.75" customShape="1" shape="-9.28,3.09 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.83,-4.73"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-8.41,-8.16 -7.29,-9.84 -5.93,-11.34 -4.37,-12.62 -2.62,-13.66 -0.75,-14.42">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="-7.22,-10.19 -7.06,-10.32"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-0.75,-14.42 1.48,-14.92 3.76,-15.05 6.03,-14.79 8.22,-14.15 10.28,-13.15">
        <lane id="ring4_5_0" index="0" speed="8.33" length="2.44" width="3.75" customShape="1" shape="3.63,-15.04 3.76,-15.05 6.04,-14.72"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="10.28,-13.15 12.04,-11.90 13.59,-10.38 14.86,-8.63 15.85,-6.70">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.99" width="3.75" customShape="1" shape="13.10,-11.10 13.67,-10.29"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="15.85,-6.70 16.54,-4.49 16.85,-2.19 16.76,0.12 16.27,2.39 15.41,4.54">
        <lane id="ring6_0_0" index="0" speed="8.33" length="1.08" width="3.75" shape="16.82,-1.52 16.78,-0.44"/>
    </edge>

    <junction id="j0" type="priority" x="7.66" y="-23.65" incLanes="e30_0" intLanes=":j0_0_0" shape="12.55,-24.39 8.81,-24.25 8.94,-20.74 12.69,-20.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="87.29" y="-32.68" z="0.15" incLanes="e7r_0" intLanes="" shape="82.90,-37.61,0.15 85.40,-34.81,0.15"/>
    <junction id="j10" type="priority" x="25.29" y="-1.82" z="0.15" incLanes="e13r_0" intLanes=":j10_0_0" shape="24.52,-2.26,0.15 25.29,-5.93,0.15 24.10,-6.27,0.15 23.08,-2.65,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="31.41" y="-0.52" z="0.15" incLanes="e40r_0" intLanes=":j11_0_0" shape="30.26,-1.06,0.15 31.04,-4.61,0.15 30.93,-4.74,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j12" type="dead_end" x="-4.17" y="-32.60" incLanes="" intLanes="" shape="-3.84,-33.70 -2.75,-37.29"/>
    <junction id="j13" type="priority" x="-13.00" y="31.58" z="0.16" incLanes="e27r_0 e0_0" intLanes=":j13_0_0 :j13_1_0" shape="-5.59,27.69,0.16 -14.70,23.78,0.16 -19.71,36.56,0.16 -12.42,39.54,0.16 -11.30,36.85,0.16 -10.40,34.88,0.16 -9.56,33.31,0.16 -8.59,31.80,0.16 -7.32,30.04,0.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="dead_end" x="-22.01" y="-36.90" z="0.01" incLanes="" intLanes="" shape="-23.43,-35.67,0.01 -20.59,-38.13,0.01"/>
    <junction id="j15" type="dead_end" x="-24.96" y="-34.28" incLanes="e35_0 e35_1" intLanes="" shape="-27.50,-32.54 -24.23,-34.78"/>
    <junction id="j16" type="priority" x="49.50" y="6.62" z="0.16" incLanes="e36_0 e33r_0" intLanes=":j16_0_0 :j16_4_0 :j16_2_0 :j16_3_0" shape="59.57,16.15,0.16 62.88,7.90,0.16 60.23,6.29,0.16 59.75,5.41,0.16 59.82,4.47,0.16 60.46,3.49,0.16 61.65,2.45,0.16 59.45,-0.59,0.16 57.38,0.40,0.16 54.64,0.83,0.16 51.25,0.72,0.16 47.21,0.05,0.16 42.51,-1.17,0.16 37.15,-2.94,0.16 35.29,6.76,0.16 40.69,7.97,0.16 44.58,9.21,0.16 47.69,10.56,0.16 50.75,12.11,0.16 54.46,13.94,0.16">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="68.38" y="-1.52" z="0.15" incLanes="e9r_0" intLanes=":j2_0_0" shape="66.07,-3.20,0.15 62.93,-5.24,0.15 63.24,-4.76,0.15 66.33,-2.64,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j3" type="dead_end" x="-22.55" y="52.75" z="0.15" incLanes="e0r_0" intLanes="" shape="-22.55,52.75,0.15 -18.51,54.40,0.15 -21.98,52.98,0.15"/>
    <junction id="j4" type="priority" x="-10.52" y="-20.48" incLanes="e16r_0" intLanes=":j4_0_0" shape="-8.01,-18.52 -5.69,-21.46 -6.89,-22.45 -7.29,-22.82 -7.67,-23.21 -8.11,-23.71 -8.69,-24.39 -11.53,-21.93 -10.33,-20.56 -9.89,-20.10 -9.42,-19.67 -8.83,-19.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="-8.44" y="19.03" z="0.15" incLanes="e22r_0" intLanes=":j5_0_0" shape="-8.34,18.72,0.15 -11.84,17.36,0.15 -8.48,19.04,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="27.00" y="1.24" z="0.18" incLanes="e15r_0" intLanes=":j6_0_0" shape="27.11,5.15,0.18 27.41,1.41,0.18 26.48,1.36,0.18 26.16,1.36,0.18 25.44,1.39,0.18 24.90,1.41,0.18 24.98,5.15,0.18 25.77,5.13,0.18 26.04,5.12,0.18 26.32,5.11,0.18 26.66,5.12,0.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-12.86" y="-19.14" z="0.01" incLanes="e32_0" intLanes=":j7_0_0" shape="-11.01,-7.00,0.01 -7.55,-8.45,0.01 -15.95,-22.69,0.01 -19.19,-20.38,0.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="dead_end" x="81.78" y="20.46" z="0.15" incLanes="e36r_0" intLanes="" shape="81.59,20.94,0.15 83.50,16.17,0.15 82.10,19.65,0.15"/>
    <junction id="j9" type="priority" x="-5.01" y="18.39" z="0.16" incLanes="e38r_0" intLanes=":j9_0_0" shape="-0.90,19.35,0.16 -3.78,16.95,0.16 -4.70,18.16,0.16 -4.97,18.63,0.16 -5.21,19.11,0.16 -5.48,19.71,0.16 -5.87,20.50,0.16 -2.53,22.20,0.16 -2.01,21.09,0.16 -1.83,20.70,0.16 -1.63,20.32,0.16 -1.34,19.90,0.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="15.41" y="4.54" incLanes="e25_0 ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="21.60,5.61 20.52,2.02 19.44,2.06 19.06,1.85 18.80,1.50 18.66,1.00 18.63,0.27 14.93,-1.16 14.61,2.06 14.24,3.16 13.64,4.18 12.77,5.29 11.55,6.68 14.36,9.16 16.54,7.13 17.49,6.64 18.54,6.32 19.85,6.02">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="2.64" y="11.92" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="4.41,13.90 3.64,10.23 1.76,10.48 1.08,10.41 0.42,10.18 -0.32,9.79 -1.25,9.22 -2.79,12.54 -1.81,13.32 -1.63,13.78 -1.67,14.28 -1.93,14.82 -2.35,15.36 0.25,18.06 1.62,16.14 2.03,15.39 2.52,14.76 3.26,14.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-7.57" y="6.36" incLanes="ring1_2_0 e12r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-1.22,13.31 0.62,10.49 -7.54,2.38 -11.01,3.79 -10.15,6.76 -10.12,7.86 -10.24,8.99 -10.40,10.36 -10.54,12.16 -6.79,12.35">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-8.41" y="-8.16" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-4.20,-10.32 -6.66,-13.15 -9.84,-13.90 -13.30,-12.44 -11.70,-4.92 -7.97,-4.53 -7.41,-7.06 -6.93,-7.87 -6.26,-8.58 -5.36,-9.34">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-0.75" y="-14.42" incLanes="e10r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="3.09,-13.19 4.17,-16.89 -4.23,-20.36 -6.25,-17.19 -10.08,-10.19 -7.62,-7.36">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="10.28" y="-13.15" incLanes="e19r_0 ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="11.57,-10.02 14.63,-12.18 13.18,-14.59 12.88,-15.55 12.75,-16.57 12.72,-17.81 12.70,-19.44 8.95,-19.23 8.68,-17.66 8.30,-17.14 7.77,-16.80 7.07,-16.64 6.22,-16.66 5.90,-13.08 8.13,-12.68 9.12,-12.25 10.02,-11.66 10.84,-10.92">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="15.85" y="-6.70" incLanes="ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="14.93,-0.96 18.72,-2.09 18.97,-3.20 19.24,-3.52 19.60,-3.67 20.06,-3.66 20.62,-3.49 22.15,-6.91 15.20,-11.37 12.14,-9.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":j16_4_0" type="internal" x="57.21" y="10.83" incLanes=":j16_1_0 e33r_0" intLanes=":j16_2_0 :j16_3_0"/>

    <connection from="e0" to="e22r" fromLane="0" toLane="0" shape="-18.09,37.23 -17.91,36.77 -17.72,36.32 -17.54,35.86 -17.35,35.41 -17.17,34.95 -16.99,34.50 -16.81,34.05 -16.62,33.59 -16.44,33.14 -16.26,32.69 -16.08,32.23 -15.90,31.78 -15.71,31.33 -15.53,30.88 -15.35,30.42 -15.17,29.97 -14.99,29.52 -14.80,29.06 -14.62,28.61 -14.44,28.16 -14.26,27.71 -14.08,27.25 -13.90,26.80 -13.72,26.34 -13.53,25.89 -13.35,25.43 -13.17,24.98 -12.98,24.52" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e10r" to="ring4_5" fromLane="0" toLane="0" speed="4.25" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e12r" to="ring2_3" fromLane="0" toLane="0" speed="4.98" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e13r" to="e40r" fromLane="0" toLane="0" speed="9.83" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e15r" to="e25" fromLane="0" toLane="0" speed="6.58" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e10r" fromLane="0" toLane="0" speed="6.56" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e19r" to="ring5_6" fromLane="0" toLane="0" speed="4.50" via=":ring5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e22r" to="e12r" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e25" to="ring0_1" fromLane="0" toLane="0" speed="4.53" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e27r" to="e0r" fromLane="0" toLane="0" speed="8.98" shape="-7.38,26.92 -7.68,27.31 -7.98,27.70 -8.28,28.09 -8.58,28.49 -8.87,28.88 -9.16,29.28 -9.45,29.68 -9.73,30.08 -10.01,30.49 -10.28,30.90 -10.55,31.31 -10.81,31.72 -11.06,32.14 -11.31,32.57 -11.55,32.99 -11.78,33.43 -12.00,33.86 -12.22,34.30 -12.43,34.75 -12.64,35.19 -12.84,35.64 -13.03,36.09 -13.23,36.54 -13.42,37.00 -13.60,37.45 -13.79,37.91 -13.98,38.37 -14.16,38.83" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e30" to="e19r" fromLane="0" toLane="0" speed="11.72" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e32" to="e35" fromLane="0" toLane="0" speed="7.84" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e33r" to="e9r" fromLane="0" toLane="0" speed="3.58" shape="36.81,-1.06 37.27,-0.89 37.73,-0.72 38.19,-0.55 38.65,-0.37 39.11,-0.19 39.57,0.00 40.02,0.18 40.47,0.38 40.92,0.59 41.36,0.79 41.81,1.01 42.25,1.22 42.69,1.43 43.13,1.65 43.58,1.86 44.02,2.08 44.46,2.29 44.90,2.51 45.34,2.73 45.76,2.97 46.17,3.22 46.58,3.48 46.98,3.75 47.37,4.03 47.75,4.33 48.12,4.63 48.48,4.95 48.84,5.28 49.19,5.62 49.53,5.95 49.89,6.26 50.26,6.55 50.64,6.80 51.04,7.02 51.45,7.22 51.87,7.37 52.30,7.50 52.74,7.59 53.19,7.64 53.66,7.65 54.11,7.59 54.56,7.48 54.99,7.33 55.40,7.15 55.79,6.93 56.17,6.68 56.53,6.40 56.86,6.09 57.18,5.76 57.48,5.39 57.77,5.00 58.03,4.59 58.29,4.16 58.54,3.73 58.79,3.30 59.06,2.88 59.33,2.47 59.62,2.07 59.92,1.68 60.23,1.30 60.55,0.93" via=":j16_2_0" dir="r" state="M"/>
    <connection from="e33r" to="e36r" fromLane="0" toLane="0" speed="11.36" shape="36.81,-1.06 37.27,-0.89 37.74,-0.71 38.20,-0.54 38.66,-0.36 39.11,-0.18 39.57,0.01 40.02,0.20 40.47,0.40 40.91,0.60 41.36,0.81 41.80,1.02 42.24,1.24 42.69,1.45 43.13,1.67 43.57,1.88 44.01,2.10 44.45,2.31 44.90,2.53 45.34,2.74 45.78,2.95 46.23,3.15 46.68,3.35 47.13,3.55 47.58,3.75 48.03,3.94 48.48,4.14 48.94,4.33 49.39,4.52 49.84,4.70 50.30,4.89 50.75,5.08 51.21,5.26 51.67,5.44 52.12,5.63 52.58,5.81 53.04,5.99 53.49,6.17 53.95,6.35 54.41,6.53 54.86,6.72 55.32,6.90 55.78,7.08 56.23,7.26 56.69,7.44 57.15,7.63 57.60,7.81 58.06,7.99 58.52,8.17 58.97,8.35 59.43,8.54 59.89,8.72 60.34,8.90 60.80,9.09 61.26,9.27 61.72,9.46 62.18,9.64" via=":j16_3_0" dir="s" state="M"/>
    <connection from="e36" to="e15r" fromLane="0" toLane="0" speed="10.32" shape="60.27,14.41 59.81,14.22 59.34,14.04 58.88,13.85 58.42,13.66 57.96,13.48 57.49,13.29 57.03,13.11 56.57,12.92 56.11,12.73 55.64,12.55 55.18,12.36 54.72,12.17 54.26,11.99 53.79,11.80 53.33,11.61 52.87,11.43 52.41,11.24 51.94,11.05 51.48,10.87 51.02,10.68 50.56,10.49 50.10,10.30 49.64,10.11 49.17,9.92 48.71,9.73 48.25,9.54 47.79,9.35 47.33,9.16 46.87,8.97 46.41,8.77 45.95,8.58 45.50,8.38 45.04,8.19 44.58,7.99 44.12,7.80 43.66,7.61 43.20,7.41 42.74,7.22 42.28,7.04 41.81,6.85 41.35,6.67 40.88,6.50 40.42,6.32 39.95,6.16 39.48,5.99 39.00,5.84 38.53,5.69 38.05,5.54 37.57,5.41 37.09,5.28 36.61,5.15 36.13,5.03 35.64,4.92" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e36" to="e9r" fromLane="0" toLane="0" speed="4.10" shape="60.27,14.41 59.86,14.15 59.46,13.88 59.08,13.59 58.73,13.27 58.40,12.94 58.10,12.58 57.83,12.20 57.59,11.80 57.40,11.38 57.24,10.94 57.11,10.49 57.01,10.02 56.94,9.55 56.91,9.07 56.90,8.59 56.91,8.11 56.96,7.62 57.03,7.14 57.12,6.66 57.23,6.19 57.37,5.72 57.52,5.26 57.69,4.80 57.88,4.36 58.10,3.93 58.33,3.51 58.59,3.10 58.88,2.71 59.18,2.33 59.50,1.96 59.84,1.61 60.19,1.26 60.55,0.93" via=":j16_1_0" dir="l" state="m"/>
    <connection from="e38r" to="e27r" fromLane="0" toLane="0" speed="5.34" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e40r" to="e33r" fromLane="0" toLane="0" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e9r" to="e7r" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e38r" fromLane="0" toLane="0" speed="3.52" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="4.98" shape="4.03,12.06 3.57,12.07 3.10,12.06 2.64,12.04 2.17,12.00 1.71,11.94 1.26,11.87 0.80,11.79 0.35,11.69 -0.10,11.57 -0.54,11.44 -0.98,11.29" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="6.23" shape="-1.16,11.20 -1.62,11.02 -2.08,10.83 -2.53,10.62 -2.97,10.39 -3.40,10.15 -3.82,9.90 -4.23,9.62 -4.64,9.34 -5.03,9.03 -5.41,8.72 -5.78,8.39 -6.13,8.05 -6.47,7.69 -6.80,7.32 -7.12,6.94 -7.42,6.55 -7.71,6.15 -7.98,5.74 -8.24,5.32 -8.48,4.89 -8.70,4.45 -8.91,4.00 -9.10,3.55 -9.28,3.09" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e32" fromLane="0" toLane="0" speed="4.30" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="4.50" shape="-9.83,-4.73 -9.72,-5.18 -9.59,-5.64 -9.45,-6.08 -9.29,-6.52 -9.12,-6.96 -8.93,-7.39 -8.73,-7.81 -8.52,-8.23 -8.28,-8.64 -8.04,-9.04 -7.78,-9.43 -7.51,-9.82 -7.22,-10.19" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="5.74" shape="-7.06,-10.32 -6.74,-10.68 -6.40,-11.03 -6.05,-11.37 -5.70,-11.70 -5.33,-12.01 -4.94,-12.31 -4.55,-12.59 -4.15,-12.86 -3.74,-13.12 -3.32,-13.36 -2.89,-13.59 -2.46,-13.80 -2.02,-13.99 -1.57,-14.17 -1.11,-14.34 -0.65,-14.48 -0.19,-14.61 0.28,-14.72 0.75,-14.82 1.23,-14.90 1.71,-14.96 2.19,-15.01 2.67,-15.04 3.15,-15.05 3.63,-15.04" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" speed="4.16" shape="6.04,-14.72 6.50,-14.63 6.96,-14.52 7.41,-14.40 7.87,-14.26 8.31,-14.11 8.75,-13.94 9.19,-13.75 9.62,-13.55 10.04,-13.34 10.45,-13.11 10.86,-12.86 11.26,-12.60 11.64,-12.33 12.02,-12.04 12.39,-11.74 12.75,-11.43 13.10,-11.10" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="e13r" fromLane="0" toLane="0" speed="4.64" via=":ring6_0_0" dir="r" state="M"/>
    <connection from="ring5_6" to="ring6_0" fromLane="0" toLane="0" speed="6.24" shape="13.67,-10.29 13.97,-9.92 14.26,-9.54 14.53,-9.15 14.79,-8.75 15.03,-8.34 15.26,-7.92 15.47,-7.50 15.67,-7.07 15.86,-6.63 16.03,-6.18 16.18,-5.73 16.32,-5.28 16.44,-4.82 16.54,-4.35 16.63,-3.88 16.70,-3.41 16.76,-2.94 16.79,-2.47 16.82,-1.99 16.82,-1.52" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_0" to="ring0_1" fromLane="0" toLane="0" speed="6.09" shape="16.78,-0.44 16.73,0.05 16.66,0.54 16.58,1.03 16.48,1.51 16.35,1.99 16.22,2.46 16.06,2.93 15.89,3.39 15.70,3.85 15.49,4.30 15.27,4.74 15.03,5.17 14.78,5.60 14.51,6.01 14.23,6.42 13.93,6.81 13.62,7.19 13.29,7.56 12.95,7.92" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e19r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e40r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e33r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_1" to="e22r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_1" to="e9r" fromLane="0" toLane="0" via=":j16_4_0" dir="l" state="m"/>
    <connection from=":j16_4" to="e9r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j16_2" to="e9r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j16_3" to="e36r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e7r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e10r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e38r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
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
