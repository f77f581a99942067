<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T17:57:31.142862+00:00 by Eclipse SUMO netconvert 1.28.0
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
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.97" length="3.02" width="6.53" shape="10.68,-24.32 10.83,-21.31"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.16" length="2.91" width="4.30" shape="23.59,-4.46 26.41,-3.78,0.15"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.66" length="3.00" width="4.08" shape="30.40,-2.94,0.15 33.30,-2.17,0.15"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.98" length="13.78" width="4.99" shape="-7.38,26.92 -7.68,27.31 -7.98,27.70 -8.28,28.09 -8.58,28.49 -8.87,28.88 -9.16,29.28 -9.45,29.68 -9.73,30.08 -10.01,30.49 -10.28,30.90 -10.55,31.31 -10.81,31.72 -11.06,32.14 -11.31,32.57 -11.55,32.99 -11.78,33.43 -12.00,33.86 -12.22,34.30 -12.43,34.75 -12.64,35.19 -12.84,35.64 -13.03,36.09 -13.23,36.54 -13.42,37.00 -13.60,37.45 -13.79,37.91 -13.98,38.37 -14.16,38.83"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.70" width="3.82" shape="-18.09,37.23 -17.91,36.77 -17.72,36.32 -17.54,35.86 -17.35,35.41 -17.17,34.95 -16.99,34.50 -16.81,34.05 -16.62,33.59 -16.44,33.14 -16.26,32.69 -16.08,32.23 -15.90,31.78 -15.71,31.33 -15.53,30.88 -15.35,30.42 -15.17,29.97 -14.99,29.52 -14.80,29.06 -14.62,28.61 -14.44,28.16 -14.26,27.71 -14.08,27.25 -13.90,26.80 -13.72,26.34 -13.53,25.89 -13.35,25.43 -13.17,24.98 -12.98,24.52"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.32" length="26.43" width="4.01" shape="60.27,14.41 59.81,14.22 59.34,14.04 58.88,13.85 58.42,13.66 57.96,13.48 57.49,13.29 57.03,13.11 56.57,12.92 56.11,12.73 55.64,12.55 55.18,12.36 54.72,12.17 54.26,11.99 53.79,11.80 53.33,11.61 52.87,11.43 52.41,11.24 51.94,11.05 51.48,10.87 51.02,10.68 50.56,10.49 50.10,10.30 49.64,10.11 49.17,9.92 48.71,9.73 48.25,9.54 47.79,9.35 47.33,9.16 46.87,8.97 46.41,8.77 45.95,8.58 45.50,8.38 45.04,8.19 44.58,7.99 44.12,7.80 43.66,7.61 43.20,7.41 42.74,7.22 42.28,7.04 41.81,6.85 41.35,6.67 40.88,6.50 40.42,6.32 39.95,6.16 39.48,5.99 39.00,5.84 38.53,5.69 38.05,5.54 37.57,5.41 37.09,5.28 36.61,5.15 36.13,5.03 35.63,4.92"/>
    </edge>
    <edge id=":j16_1" function="internal">
        <lane id=":j16_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="3.79" width="8.41" shape="60.27,14.41 59.86,14.15 59.46,13.88 59.08,13.59 58.73,13.27 58.40,12.94 58.10,12.58 57.83,12.20 57.59,11.80"/>
    </edge>
    <edge id=":j16_4" function="internal">
        <lane id=":j16_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.10" length="12.07" width="8.41" shape="57.59,11.80 57.40,11.38 57.24,10.94 57.11,10.49 57.01,10.02 56.94,9.55 56.91,9.07 56.90,8.59 56.91,8.11 56.96,7.62 57.03,7.14 57.12,6.66 57.23,6.19 57.37,5.72 57.52,5.26 57.69,4.80 57.88,4.36 58.10,3.93 58.33,3.51 58.59,3.10 58.88,2.71 59.18,2.33 59.50,1.96 59.84,1.61 60.19,1.26 60.55,0.93"/>
    </edge>
    <edge id=":j16_2" function="internal">
        <lane id=":j16_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.57" length="29.23" width="8.41" shape="36.81,-1.06 37.27,-0.89 37.73,-0.72 38.19,-0.55 38.65,-0.37 39.11,-0.19 39.57,0.00 40.02,0.18 40.47,0.38 40.92,0.59 41.36,0.79 41.81,1.01 42.25,1.22 42.69,1.43 43.13,1.65 43.58,1.86 44.02,2.08 44.46,2.29 44.90,2.51 45.34,2.73 45.76,2.97 46.17,3.22 46.58,3.48 46.98,3.75 47.37,4.03 47.75,4.33 48.12,4.63 48.48,4.95 48.84,5.28 49.19,5.62 49.53,5.95 49.89,6.26 50.26,6.55 50.64,6.80 51.04,7.02 51.45,7.22 51.87,7.37 52.30,7.50 52.74,7.59 53.19,7.64 53.66,7.65 54.11,7.59 54.56,7.48 54.99,7.33 55.40,7.15 55.79,6.93 56.17,6.68 56.53,6.40 56.86,6.09 57.18,5.76 57.48,5.39 57.77,5.00 58.03,4.59 58.29,4.16 58.54,3.73 58.79,3.30 59.06,2.88 59.33,2.47 59.62,2.07 59.92,1.68 60.23,1.30 60.55,0.93"/>
    </edge>
    <edge id=":j16_3" function="internal">
        <lane id=":j16_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.36" length="27.55" width="5.50" shape="36.81,-1.06 37.27,-0.89 37.74,-0.71 38.20,-0.54 38.66,-0.36 39.11,-0.18 39.57,0.01 40.02,0.20 40.47,0.40 40.91,0.60 41.36,0.81 41.80,1.02 42.24,1.24 42.69,1.45 43.13,1.67 43.57,1.88 44.01,2.10 44.45,2.31 44.90,2.53 45.34,2.74 45.78,2.95 46.23,3.15 46.68,3.35 47.13,3.55 47.58,3.75 48.03,3.94 48.48,4.14 48.94,4.33 49.39,4.52 49.84,4.70 50.30,4.89 50.75,5.08 51.21,5.26 51.67,5.44 52.12,5.63 52.58,5.81 53.04,5.99 53.49,6.17 53.95,6.35 54.41,6.53 54.86,6.72 55.32,6.90 55.78,7.08 56.23,7.26 56.69,7.44 57.15,7.63 57.60,7.81 58.06,7.99 58.52,8.17 58.97,8.35 59.43,8.54 59.89,8.72 60.34,8.90 60.80,9.09 61.26,9.27 61.72,9.46 62.18,9.64"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="3.05" width="9.45" shape="64.02,-2.58,0.15 64.14,-2.77,0.15 64.25,-2.94,0.15 64.34,-3.11,0.15 64.41,-3.26,0.15 64.47,-3.40,0.15 64.52,-3.53,0.15 64.56,-3.66,0.15 64.59,-3.78,0.15 64.62,-3.90,0.15 64.65,-4.02,0.15 64.68,-4.14,0.15 64.72,-4.27,0.15 64.76,-4.39,0.15 64.80,-4.53,0.15 64.86,-4.67,0.15 64.93,-4.82,0.15 65.02,-4.99,0.15 65.12,-5.16,0.15 65.24,-5.36,0.15"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.65" length="4.56" width="4.30" shape="-10.11,-23.16 -9.89,-22.90 -9.69,-22.67 -9.50,-22.46 -9.34,-22.27 -9.19,-22.10 -9.05,-21.94 -8.91,-21.79 -8.78,-21.65 -8.65,-21.52 -8.53,-21.40 -8.39,-21.27 -8.26,-21.14 -8.11,-21.01 -7.95,-20.87 -7.77,-20.73 -7.57,-20.57 -7.36,-20.39 -7.12,-20.20 -6.85,-19.99"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.17" width="3.82" shape="-10.18,18.24 -10.11,18.09"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.36" length="2.32" width="4.31" shape="27.26,3.28 27.09,3.26 26.93,3.25 26.79,3.24 26.66,3.23 26.54,3.23 26.44,3.22 26.34,3.22 26.24,3.22 26.15,3.23 26.06,3.23 25.96,3.23 25.87,3.24 25.77,3.25 25.66,3.25 25.54,3.26 25.41,3.26 25.27,3.27 25.11,3.27 24.94,3.28"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.60" length="11.69" width="4.61" shape="-11.03,-11.88 -11.32,-12.57 -11.60,-13.20 -11.89,-13.77 -12.17,-14.29 -12.45,-14.77 -12.74,-15.21 -13.03,-15.63 -13.33,-16.02 -13.64,-16.41 -13.96,-16.79 -14.29,-17.18 -14.64,-17.58 -15.00,-18.00 -15.39,-18.46 -15.79,-18.95 -16.21,-19.48 -16.66,-20.07 -17.14,-20.72 -17.64,-21.44"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.37" length="3.72" width="4.11" shape="-2.34,18.15 -2.52,18.36 -2.67,18.56 -2.81,18.74 -2.93,18.90 -3.04,19.05 -3.14,19.20 -3.22,19.33 -3.30,19.47 -3.37,19.60 -3.44,19.73 -3.50,19.86 -3.57,20.00 -3.63,20.15 -3.71,20.31 -3.78,20.48 -3.87,20.67 -3.97,20.87 -4.08,21.10 -4.20,21.35"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.37" length="8.54" width="4.00" shape="20.57,3.96 19.97,4.13 19.42,4.28 18.91,4.41 18.44,4.52 18.01,4.63 17.61,4.73 17.24,4.82 16.88,4.93 16.55,5.04 16.23,5.16 15.92,5.30 15.61,5.47 15.30,5.67 14.98,5.89 14.65,6.16 14.31,6.47 13.95,6.82 13.56,7.23 13.15,7.70"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="6.14" length="9.59" width="4.00" shape="16.80,-0.94 16.77,-0.41 16.72,0.06 16.66,0.53 16.57,1.00 16.48,1.47 16.36,1.93 16.23,2.39 16.08,2.84 15.92,3.29 15.74,3.73 15.55,4.17 15.34,4.59 15.12,5.01 14.88,5.43 14.62,5.83 14.36,6.22 14.07,6.61 13.78,6.98 13.47,7.35 13.15,7.70"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.44" length="8.67" width="4.57" shape="6.62,11.52 6.00,11.65 5.44,11.78 4.94,11.92 4.50,12.06 4.10,12.21 3.74,12.38 3.41,12.55 3.10,12.74 2.82,12.94 2.54,13.15 2.27,13.39 2.00,13.65 1.73,13.92 1.44,14.22 1.13,14.55 0.79,14.90 0.42,15.28 0.00,15.69 -0.46,16.13"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="6.06" length="9.85" width="4.00" shape="6.62,11.52 6.14,11.63 5.66,11.72 5.17,11.80 4.68,11.86 4.19,11.90 3.70,11.92 3.21,11.92 2.72,11.91 2.22,11.88 1.73,11.83 1.25,11.76 0.76,11.68 0.28,11.57 -0.20,11.45 -0.67,11.31 -1.14,11.16 -1.60,10.99 -2.05,10.80 -2.50,10.59 -2.94,10.37"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="6.20" length="8.69" width="4.00" shape="-3.37,10.12 -3.78,9.87 -4.19,9.61 -4.58,9.33 -4.97,9.04 -5.34,8.73 -5.70,8.41 -6.05,8.08 -6.39,7.73 -6.72,7.38 -7.03,7.01 -7.33,6.63 -7.61,6.24 -7.89,5.85 -8.14,5.44 -8.39,5.02 -8.61,4.59 -8.82,4.16 -9.02,3.72"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.65" length="7.96" width="4.00" shape="-8.63,11.53 -8.60,10.95 -8.56,10.41 -8.51,9.93 -8.46,9.48 -8.41,9.07 -8.35,8.70 -8.31,8.34 -8.26,8.01 -8.23,7.68 -8.21,7.36 -8.20,7.04 -8.22,6.71 -8.25,6.37 -8.30,6.01 -8.38,5.63 -8.49,5.21 -8.63,4.76 -8.81,4.26 -9.02,3.72"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.92" length="7.91" width="4.62" shape="-9.91,-3.99 -9.85,-4.57 -9.79,-5.10 -9.75,-5.58 -9.71,-6.01 -9.69,-6.41 -9.68,-6.78 -9.68,-7.13 -9.69,-7.46 -9.72,-7.78 -9.76,-8.09 -9.81,-8.41 -9.89,-8.73 -9.98,-9.06 -10.09,-9.42 -10.22,-9.80 -10.37,-10.21 -10.54,-10.65 -10.73,-11.15 -10.95,-11.69"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="5.93" length="9.49" width="4.00" shape="-9.91,-3.99 -9.81,-4.46 -9.70,-4.92 -9.57,-5.37 -9.43,-5.83 -9.27,-6.27 -9.09,-6.72 -8.90,-7.15 -8.70,-7.58 -8.48,-8.00 -8.24,-8.41 -7.99,-8.81 -7.73,-9.21 -7.45,-9.59 -7.16,-9.97 -6.85,-10.33 -6.54,-10.69 -6.21,-11.03 -5.87,-11.36 -5.51,-11.67 -5.15,-11.98"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.25" length="8.84" width="4.00" shape="-4.33,-18.15 -3.80,-17.78 -3.32,-17.44 -2.87,-17.13 -2.47,-16.83 -2.10,-16.56 -1.75,-16.31 -1.42,-16.08 -1.10,-15.88 -0.78,-15.70 -0.46,-15.54 -0.13,-15.40 0.22,-15.28 0.58,-15.18 0.98,-15.11 1.41,-15.05 1.89,-15.02 2.41,-15.01 2.99,-15.01 3.63,-15.04"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="5.99" length="9.30" width="4.00" shape="-5.00,-12.11 -4.61,-12.41 -4.21,-12.69 -3.81,-12.96 -3.39,-13.21 -2.96,-13.45 -2.52,-13.67 -2.08,-13.88 -1.63,-14.07 -1.17,-14.24 -0.71,-14.40 -0.24,-14.54 0.23,-14.67 0.71,-14.77 1.19,-14.86 1.68,-14.93 2.16,-14.99 2.65,-15.02 3.14,-15.04 3.63,-15.04"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.88" length="9.46" width="4.00" shape="10.87,-18.32 10.92,-17.63 10.96,-17.00 11.01,-16.43 11.07,-15.91 11.13,-15.44 11.21,-15.00 11.29,-14.60 11.39,-14.22 11.51,-13.85 11.65,-13.50 11.81,-13.15 11.99,-12.80 12.19,-12.43 12.43,-12.05 12.69,-11.65 12.99,-11.22 13.32,-10.75 13.69,-10.24 14.10,-9.68"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="6.28" length="11.91" width="4.00" shape="3.90,-15.03 4.40,-15.00 4.89,-14.95 5.38,-14.89 5.87,-14.80 6.35,-14.70 6.84,-14.58 7.31,-14.44 7.78,-14.29 8.25,-14.12 8.71,-13.93 9.16,-13.72 9.60,-13.50 10.04,-13.26 10.46,-13.01 10.88,-12.74 11.28,-12.45 11.68,-12.15 12.06,-11.84 12.43,-11.51 12.79,-11.17 13.14,-10.82 13.47,-10.45 13.79,-10.07 14.10,-9.68"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.29" length="8.06" width="4.39" shape="14.22,-9.51 14.57,-9.04 14.90,-8.63 15.22,-8.27 15.52,-7.96 15.81,-7.69 16.09,-7.46 16.37,-7.26 16.65,-7.08 16.94,-6.93 17.24,-6.79 17.55,-6.67 17.87,-6.54 18.22,-6.42 18.59,-6.30 18.98,-6.16 19.41,-6.01 19.87,-5.83 20.38,-5.63 20.92,-5.40"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="6.28" length="9.08" width="4.00" shape="14.22,-9.51 14.49,-9.12 14.76,-8.72 15.00,-8.31 15.23,-7.89 15.45,-7.47 15.65,-7.03 15.84,-6.59 16.01,-6.15 16.16,-5.70 16.30,-5.24 16.42,-4.78 16.53,-4.31 16.62,-3.84 16.69,-3.37 16.75,-2.90 16.79,-2.42 16.81,-1.94 16.81,-1.47 16.80,-0.99"/>
    </edge>

    <edge id="e0" from="j3" to="j13" priority="1" shape="-22.55,52.75,0.15 -16.47,37.89,0.15">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="3.50" shape="-24.17,52.09,0.15 -18.09,37.23,0.15"/>
    </edge>
    <edge id="e0r" from="j13" to="j3" priority="1" shape="-16.47,37.89,0.15 -22.55,52.75,0.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="4.99" shape="-14.16,38.83,0.15 -20.24,53.69,0.15"/>
    </edge>
    <edge id="e10r" from="j4" to="ring4" priority="1" spreadType="center" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -4.94,-18.56 -4.55,-18.29 -4.16,-18.03 -3.78,-17.77 -3.41,-17.49 -3.06,-17.20 -2.72,-16.91 -2.39,-16.60 -2.08,-16.27 -1.78,-15.94 -1.50,-15.58 -1.24,-15.21 -0.99,-14.82 -0.75,-14.42">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.12" width="4.30" shape="-6.85,-19.99 -6.47,-19.69 -6.09,-19.40 -5.71,-19.12 -5.33,-18.84 -4.94,-18.56 -4.55,-18.29 -4.33,-18.15"/>
    </edge>
    <edge id="e12r" from="j5" to="ring2" priority="1" spreadType="center" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.65,11.93 -8.63,11.44 -8.61,10.95 -8.58,10.47 -8.54,9.99 -8.48,9.52 -8.41,9.06 -8.32,8.59 -8.21,8.14 -8.08,7.69 -7.94,7.24 -7.77,6.80 -7.57,6.36">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.76" width="3.82" shape="-10.11,18.09 -9.93,17.63 -9.76,17.17 -9.59,16.71 -9.44,16.24 -9.29,15.77 -9.16,15.30 -9.04,14.83 -8.94,14.35 -8.85,13.87 -8.77,13.39 -8.71,12.90 -8.67,12.42 -8.65,11.93 -8.63,11.53"/>
    </edge>
    <edge id="e13r" from="ring6" to="j10" priority="1" spreadType="center" shape="15.85,-6.70 16.32,-6.69 16.78,-6.65 17.23,-6.59 17.68,-6.51 18.12,-6.41 18.55,-6.29 18.98,-6.16 19.41,-6.02 19.84,-5.86 20.27,-5.68 20.69,-5.50 21.12,-5.31 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.80,-4.40 24.27,-4.28">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.83" width="4.39" shape="20.92,-5.40 21.12,-5.31 21.55,-5.13 21.99,-4.96 22.43,-4.81 22.88,-4.66 23.34,-4.53 23.59,-4.46"/>
    </edge>
    <edge id="e15r" from="j16" to="j6" priority="1" shape="36.02,2.95 35.56,2.86 35.07,2.76 34.58,2.66 34.09,2.55 32.23,2.14 31.75,2.03 31.12,1.90 30.36,1.74 29.87,1.65 29.20,1.53 28.71,1.44 28.21,1.37 27.72,1.31 27.00,1.24">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.54" width="4.01" shape="35.64,4.92 35.17,4.83 34.67,4.72 34.16,4.62 33.66,4.51 31.80,4.10 31.33,3.99 30.71,3.86 29.97,3.71 29.51,3.62 28.84,3.50 28.39,3.42 27.95,3.36 27.51,3.30 27.26,3.28"/>
    </edge>
    <edge id="e16r" from="j14" to="j4" priority="1" spreadType="center" shape="-22.01,-36.90 -10.11,-23.16">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.18" width="4.27" customShape="1" shape="-22.01,-36.90 -10.11,-23.16"/>
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" spreadType="center" shape="10.84,-22.03 10.83,-21.55 10.82,-21.06 10.81,-20.58 10.81,-20.10 10.82,-19.62 10.83,-19.15 10.85,-18.68 10.88,-18.20 10.90,-17.73 10.91,-17.26 10.90,-16.80 10.88,-16.34 10.85,-15.88 10.80,-15.42 10.73,-14.96 10.65,-14.51 10.54,-14.05 10.42,-13.60 10.28,-13.15">
        <lane id="e19r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="6.53" shape="10.83,-21.31 10.82,-21.06 10.81,-20.58 10.81,-20.10 10.82,-19.62 10.83,-19.15 10.85,-18.68 10.87,-18.32"/>
    </edge>
    <edge id="e22r" from="j13" to="j5" priority="1" shape="-11.22,25.27 -11.01,24.78 -10.76,24.19 -10.36,23.27 -9.95,22.36 -9.69,21.77 -9.28,20.86 -8.87,19.95 -8.45,19.05">
        <lane id="e22r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.87" width="3.82" shape="-12.98,24.52 -12.77,24.03 -12.51,23.43 -12.11,22.50 -11.69,21.58 -11.43,20.99 -11.02,20.08 -10.61,19.15 -10.18,18.24"/>
    </edge>
    <edge id="e25" from="j6" to="ring0" priority="1" spreadType="center" shape="25.39,3.27 24.90,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.04,3.82 20.57,3.96 20.10,4.09 19.64,4.21 19.17,4.32 18.71,4.41 18.24,4.49 17.77,4.55 17.31,4.59 16.84,4.61 16.36,4.61 15.89,4.59 15.41,4.54">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.44" width="4.31" shape="24.94,3.28 24.41,3.29 23.92,3.32 23.43,3.37 22.94,3.42 22.46,3.50 21.98,3.59 21.51,3.70 21.04,3.82 20.57,3.96"/>
    </edge>
    <edge id="e27r" from="j9" to="j13" priority="1" shape="-5.01,18.39 -5.23,18.84 -5.46,19.29 -6.01,20.37 -7.77,23.85 -8.01,24.29 -8.28,24.71 -8.47,24.97 -8.77,25.37 -9.09,25.76 -9.53,26.30">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.43" width="4.11" shape="-4.20,21.35 -5.94,24.78 -6.24,25.34 -6.58,25.86 -6.82,26.19 -7.15,26.64 -7.38,26.92"/>
    </edge>
    <edge id="e30" from="j12" to="j0" priority="1" shape="-4.17,-32.60 1.74,-30.81 2.21,-30.67 2.69,-30.51 3.16,-30.36 3.63,-30.19 4.10,-30.02 4.57,-29.85 5.53,-29.48 5.90,-29.27 6.25,-28.93 6.49,-28.55 6.70,-28.10 6.85,-27.67 7.24,-26.56 7.40,-26.08 7.51,-25.60 7.60,-25.11 7.65,-24.61 7.67,-24.11 7.66,-23.66">
        <lane id="e30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.83" width="6.04" shape="-3.29,-35.49 2.61,-33.70 3.12,-33.55 3.63,-33.38 4.13,-33.22 4.66,-33.03 5.13,-32.86 5.64,-32.68 6.74,-32.25 7.73,-31.71 8.61,-30.85 9.14,-29.99 9.50,-29.24 9.70,-28.67 10.09,-27.55 10.31,-26.90 10.47,-26.21 10.59,-25.53 10.66,-24.82 10.68,-24.32"/>
    </edge>
    <edge id="e32" from="ring3" to="j7" priority="1" spreadType="center" shape="-8.41,-8.16 -8.75,-8.50 -9.06,-8.85 -9.37,-9.22 -9.65,-9.59 -9.92,-9.98 -10.18,-10.38 -10.43,-10.78 -10.66,-11.19 -10.89,-11.62 -11.09,-12.06 -11.28,-12.51 -11.46,-12.96 -11.64,-13.41 -11.82,-13.87 -12.00,-14.32 -12.18,-14.78">
        <lane id="e32_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="4.62" shape="-10.95,-11.69 -11.03,-11.88"/>
    </edge>
    <edge id="e33r" from="j11" to="j16" priority="1" shape="31.41,-0.52,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.31,0.93,0.15 36.61,1.05,0.15">
        <lane id="e33r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.68" width="4.08" shape="33.30,-2.17,0.15 33.48,-2.13,0.15 34.04,-1.97,0.15 34.52,-1.83,0.15 35.04,-1.68,0.15 35.55,-1.50,0.15 36.05,-1.34,0.15 36.55,-1.16,0.15 36.81,-1.06,0.15"/>
    </edge>
    <edge id="e35" from="j7" to="j15" priority="1" spreadType="center" shape="-14.39,-18.80 -14.73,-19.34 -24.96,-34.28">
        <lane id="e35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.69" width="4.61" customShape="1" shape="-17.64,-21.44 -25.95,-33.60"/>
        <lane id="e35_1" index="1" allow="emergency authority" speed="13.89" length="14.69" width="0.22" customShape="1" shape="-15.69,-22.87 -23.97,-34.95"/>
    </edge>
    <edge id="e36" from="j8" to="j16" priority="1" shape="81.78,20.46,0.15 61.16,12.19,0.15">
        <lane id="e36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="4.78" shape="80.89,22.68,0.15 60.27,14.41,0.15"/>
    </edge>
    <edge id="e36r" from="j16" to="j8" priority="1" shape="61.16,12.19,0.15 81.78,20.46,0.15">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="5.50" shape="62.18,9.64,0.15 82.80,17.91,0.15"/>
    </edge>
    <edge id="e38r" from="ring1" to="j9" priority="1" spreadType="center" shape="2.64,11.92 2.44,12.35 2.23,12.77 1.99,13.17 1.75,13.56 1.48,13.94 1.20,14.31 0.91,14.67 0.61,15.02 0.30,15.37 -0.03,15.71 -0.36,16.04 -0.71,16.37 -1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15">
        <lane id="e38r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.76" width="4.57" shape="-0.46,16.13 -0.71,16.37 -1.05,16.71 -1.38,17.06 -1.71,17.41 -2.03,17.78 -2.34,18.15"/>
    </edge>
    <edge id="e40r" from="j10" to="j11" priority="1" shape="25.29,-1.82,0.15 26.78,-1.51,0.15 29.84,-0.86,0.15 31.41,-0.52,0.15">
        <lane id="e40r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.07" width="4.30" shape="26.41,-3.78,0.15 27.22,-3.61,0.15 30.29,-2.96,0.15 30.40,-2.94,0.15"/>
    </edge>
    <edge id="e7r" from="j2" to="j1" priority="1" shape="68.38,-1.52,0.15 69.47,-3.20,0.15 69.73,-3.62,0.15 70.00,-4.05,0.15 70.26,-4.47,0.15 70.52,-4.90,0.15 70.77,-5.33,0.15 71.03,-5.76,0.15 71.28,-6.19,0.15 71.53,-6.62,0.15 71.78,-7.06,0.15 72.02,-7.49,0.15 72.27,-7.93,0.15 72.51,-8.37,0.15 72.75,-8.81,0.15 72.99,-9.25,0.15 73.22,-9.69,0.15 73.45,-10.13,0.15 73.68,-10.58,0.15 73.91,-11.02,0.15 74.13,-11.47,0.15 74.36,-11.92,0.15 74.58,-12.36,0.15 74.80,-12.81,0.15 75.01,-13.27,0.15 75.23,-13.72,0.15 75.44,-14.17,0.15 75.65,-14.63,0.15 75.85,-15.08,0.15 78.00,-19.88,0.15 78.21,-20.33,0.15 78.43,-20.79,0.15 78.64,-21.24,0.15 78.87,-21.68,0.15 79.10,-22.13,0.15 79.34,-22.57,0.15 79.58,-23.00,0.15 79.83,-23.44,0.15 80.08,-23.87,0.15 80.34,-24.30,0.15 80.60,-24.72,0.15 80.87,-25.14,0.15 81.15,-25.56,0.15 81.43,-25.97,0.15 81.71,-26.38,0.15 82.01,-26.79,0.15 82.30,-27.19,0.15 82.60,-27.59,0.15 82.91,-27.99,0.15 83.22,-28.38,0.15 83.54,-28.76,0.15 83.86,-29.15,0.15 84.19,-29.52,0.15 84.52,-29.90,0.15 84.86,-30.27,0.15 85.20,-30.63,0.15 85.54,-30.99,0.15 85.89,-31.35,0.15 86.25,-31.70,0.15 86.61,-32.05,0.15 86.97,-32.39,0.15 87.29,-32.68,0.15">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.40" width="9.45" shape="65.24,-5.36,0.15 65.50,-5.76,0.15 65.72,-6.12,0.15 65.99,-6.55,0.15 66.23,-6.94,0.15 66.46,-7.31,0.15 66.71,-7.74,0.15 66.97,-8.17,0.15 67.20,-8.56,0.15 67.43,-8.97,0.15 67.66,-9.38,0.15 67.90,-9.81,0.15 68.14,-10.23,0.15 68.36,-10.63,0.15 68.60,-11.07,0.15 68.82,-11.48,0.15 69.03,-11.88,0.15 69.25,-12.30,0.15 69.48,-12.75,0.15 69.69,-13.15,0.15 69.90,-13.58,0.15 70.14,-14.05,0.15 70.34,-14.45,0.15 70.53,-14.83,0.15 70.74,-15.29,0.15 70.97,-15.76,0.15 71.15,-16.15,0.15 71.34,-16.57,0.15 71.54,-17.01,0.15 73.69,-21.82,0.15 73.94,-22.35,0.15 74.16,-22.81,0.15 74.40,-23.33,0.15 74.67,-23.85,0.15 74.92,-24.34,0.15 75.20,-24.85,0.15 75.46,-25.32,0.15 75.73,-25.79,0.15 76.02,-26.28,0.15 76.31,-26.77,0.15 76.60,-27.24,0.15 76.92,-27.73,0.15 77.23,-28.20,0.15 77.53,-28.63,0.15 77.85,-29.11,0.15 78.19,-29.57,0.15 78.50,-29.99,0.15 78.84,-30.45,0.15 79.19,-30.91,0.15 79.56,-31.37,0.15 79.91,-31.78,0.15 80.27,-32.22,0.15 80.64,-32.64,0.15 81.00,-33.05,0.15 81.40,-33.49,0.15 81.76,-33.87,0.15 82.13,-34.26,0.15 82.55,-34.69,0.15 82.96,-35.09,0.15 83.34,-35.46,0.15 83.76,-35.86,0.15 84.12,-36.18,0.15"/>
    </edge>
    <edge id="e9r" from="j16" to="j2" priority="1" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 68.38,-1.52,0.15">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.96" width="8.41" shape="60.55,0.93,0.15 60.91,0.67,0.15 61.19,0.46,0.15 61.49,0.22,0.15 61.78,-0.03,0.15 62.06,-0.29,0.15 62.36,-0.56,0.15 62.64,-0.84,0.15 62.87,-1.09,0.15 63.12,-1.38,0.15 63.39,-1.69,0.15 63.59,-1.94,0.15 63.76,-2.20,0.15 64.02,-2.58,0.15"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="15.41,4.54 14.24,6.44 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.87,11.86 2.64,11.92">
        <lane id="ring0_1_0" index="0" speed="8.33" length="7.68" width="4.00" shape="13.15,7.70 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 6.62,11.52"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="2.64,11.92 0.66,11.67 -1.27,11.12 -3.09,10.30 -4.78,9.21 -6.28,7.89 -7.57,6.36">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.49" width="4.00" shape="-2.94,10.37 -3.09,10.30 -3.37,10.12"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-7.57,6.36 -8.71,4.49 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.90,-4.05 -9.33,-6.16 -8.41,-8.16">
        <lane id="ring2_3_0" index="0" speed="8.33" length="7.87" width="4.00" shape="-9.02,3.72 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.91,-3.99"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-8.41,-8.16 -7.29,-9.84 -5.93,-11.34 -4.37,-12.62 -2.62,-13.66 -0.75,-14.42">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-5.15,-11.98 -5.00,-12.11"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-0.75,-14.42 1.48,-14.92 3.76,-15.05 6.03,-14.79 8.22,-14.15 10.28,-13.15">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.27" width="4.00" shape="3.63,-15.04 3.76,-15.05 3.90,-15.03"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="10.28,-13.15 12.04,-11.90 13.59,-10.38 14.86,-8.63 15.85,-6.70">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="4.00" shape="14.10,-9.68 14.22,-9.51"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="15.85,-6.70 16.54,-4.49 16.85,-2.19 16.76,0.12 16.27,2.39 15.41,4.54">
        <lane id="ring6_0_0" index="0" speed="8.33" length="0.10" width="4.00" shape="16.80,-0.99 16.80,-0.89"/>
    </edge>

    <junction id="j0" type="priority" x="7.66" y="-23.65" incLanes="e30_0" intLanes=":j0_0_0" shape="13.71,-24.27 7.66,-24.38 7.56,-21.38 14.09,-21.24 14.02,-22.33 13.93,-22.71 13.84,-23.09 13.76,-23.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="87.29" y="-32.68" z="0.15" incLanes="e7r_0" intLanes="" shape="80.94,-39.68,0.15 87.29,-32.68,0.15"/>
    <junction id="j10" type="priority" x="25.29" y="-1.82" z="0.15" incLanes="e13r_0" intLanes=":j10_0_0" shape="25.98,-1.68,0.15 26.85,-5.89,0.15 24.14,-6.59,0.15 23.05,-2.33,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="31.41" y="-0.52" z="0.15" incLanes="e40r_0" intLanes=":j11_0_0" shape="32.87,-0.18,0.15 33.73,-4.17,0.15 30.85,-5.04,0.15 29.94,-0.84,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j12" type="dead_end" x="-4.17" y="-32.60" incLanes="" intLanes="" shape="-4.17,-32.60 -2.42,-38.38"/>
    <junction id="j13" type="priority" x="-13.00" y="31.58" z="0.16" incLanes="e27r_0 e0_0" intLanes=":j13_0_0 :j13_1_0" shape="-5.42,27.75,0.16 -14.73,23.77,0.16 -19.71,36.56,0.16 -11.85,39.78,0.16 -10.76,37.08,0.16 -9.95,35.07,0.16 -9.21,33.44,0.16 -8.34,31.89,0.16 -7.14,30.10,0.16">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="dead_end" x="-22.01" y="-36.90" z="0.01" incLanes="" intLanes="" shape="-23.62,-35.50,0.01 -20.40,-38.30,0.01"/>
    <junction id="j15" type="dead_end" x="-24.96" y="-34.28" incLanes="e35_0 e35_1" intLanes="" shape="-27.86,-32.30 -23.88,-35.02"/>
    <junction id="j16" type="priority" x="49.50" y="6.62" z="0.16" incLanes="e36_0 e33r_0" intLanes=":j16_0_0 :j16_4_0 :j16_2_0 :j16_3_0" shape="59.38,16.63,0.16 63.21,7.09,0.16 62.02,6.32,0.16 61.85,5.88,0.16 61.95,5.41,0.16 62.32,4.90,0.16 62.98,4.36,0.16 58.13,-2.51,0.16 55.73,-1.24,0.16 52.89,-0.52,0.16 49.62,-0.35,0.16 45.92,-0.72,0.16 41.78,-1.63,0.16 37.20,-3.09,0.16 35.25,6.89,0.16 40.63,8.14,0.16 44.50,9.45,0.16 47.58,10.88,0.16 50.59,12.50,0.16 54.29,14.40,0.16">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="68.38" y="-1.52" z="0.15" incLanes="e9r_0" intLanes=":j2_0_0" shape="69.21,-2.80,0.15 61.26,-7.91,0.15 60.90,-6.83,0.15 60.93,-6.40,0.15 60.95,-5.97,0.15 60.86,-5.50,0.15 60.53,-4.90,0.15 67.53,-0.25,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j3" type="dead_end" x="-22.55" y="52.75" z="0.15" incLanes="e0r_0" intLanes="" shape="-22.55,52.75,0.15 -17.93,54.64,0.15 -22.55,52.75,0.15"/>
    <junction id="j4" type="priority" x="-10.52" y="-20.48" incLanes="e16r_0" intLanes=":j4_0_0" shape="-8.18,-18.30 -5.52,-21.68 -6.71,-22.65 -7.11,-23.01 -7.48,-23.40 -7.92,-23.89 -8.50,-24.56 -11.72,-21.76 -10.52,-20.37 -10.07,-19.91 -9.60,-19.47 -9.01,-18.96">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="-8.44" y="19.03" z="0.15" incLanes="e22r_0" intLanes=":j5_0_0" shape="-8.31,18.73,0.15 -11.87,17.34,0.15 -11.91,17.43,0.15 -8.45,19.05,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="27.00" y="1.24" z="0.18" incLanes="e15r_0" intLanes=":j6_0_0" shape="27.07,5.28,0.18 27.45,1.28,0.18 26.49,1.18,0.18 26.16,1.15,0.18 25.82,1.13,0.18 25.41,1.12,0.18 24.90,1.12,0.18 24.99,5.43,0.18 25.73,5.36,0.18 26.01,5.31,0.18 26.28,5.27,0.18 26.61,5.25,0.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-12.86" y="-19.14" z="0.01" incLanes="e32_0" intLanes=":j7_0_0" shape="-12.78,-10.25,0.01 -8.44,-11.96,0.01 -15.60,-22.94,0.01 -19.50,-20.08,0.01 -18.03,-18.01,0.01 -16.89,-16.51,0.01 -15.93,-15.29,0.01 -15.02,-14.04,0.01 -14.01,-12.46,0.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="dead_end" x="81.78" y="20.46" z="0.15" incLanes="e36r_0" intLanes="" shape="81.78,20.46,0.15 83.83,15.36,0.15 81.78,20.46,0.15"/>
    <junction id="j9" type="priority" x="-5.01" y="18.39" z="0.16" incLanes="e38r_0" intLanes=":j9_0_0" shape="-0.59,19.62,0.16 -4.09,16.68,0.16 -4.97,17.93,0.16 -5.20,18.43,0.16 -5.39,18.94,0.16 -5.63,19.56,0.16 -6.05,20.44,0.16 -2.36,22.25,0.16 -1.80,21.19,0.16 -1.58,20.85,0.16 -1.33,20.52,0.16 -1.02,20.13,0.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="15.41" y="4.54" incLanes="e25_0 ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="20.37,6.25 20.77,1.66 19.62,1.70 19.23,1.47 18.95,1.08 18.80,0.53 18.77,-0.18 14.83,-1.71 14.35,1.77 13.86,3.25 13.20,4.57 12.37,5.71 11.42,6.63 14.87,8.76 16.53,7.26 17.27,6.93 18.09,6.73 19.09,6.54">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="2.64" y="11.92" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="6.67,13.54 6.56,9.48 3.48,10.11 1.96,10.02 0.43,9.68 -1.10,9.07 -2.64,8.21 -3.23,12.43 -2.21,13.16 -2.02,13.59 -2.03,14.06 -2.25,14.57 -2.65,15.07 1.72,17.18 3.29,15.39 3.87,14.76 4.53,14.26 5.41,13.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-7.57" y="6.36" incLanes="ring1_2_0 e12r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-4.94,11.49 -1.74,8.71 -4.50,7.24 -5.34,6.48 -6.00,5.55 -6.61,4.32 -7.29,2.66 -10.75,4.77 -10.15,6.88 -10.14,7.67 -10.24,8.47 -10.39,9.44 -10.51,10.72 -6.76,12.35 -6.52,11.37 -6.26,11.14 -5.91,11.09 -5.47,11.20">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-8.41" y="-8.16" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-2.79,-11.23 -6.28,-13.64 -7.64,-12.89 -8.21,-12.87 -8.71,-13.10 -9.14,-13.56 -9.48,-14.23 -13.05,-10.79 -11.97,-8.66 -11.63,-7.87 -11.46,-7.07 -11.49,-6.10 -11.76,-4.83 -7.99,-3.12 -7.16,-6.41 -6.40,-7.83 -5.42,-9.11 -4.22,-10.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-0.75" y="-14.42" incLanes="e10r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="4.08,-13.00 3.20,-17.02 0.95,-17.15 0.19,-17.46 -0.52,-17.93 -1.32,-18.57 -2.36,-19.39 -6.31,-16.90 -5.37,-15.84 -5.26,-15.29 -5.40,-14.73 -5.77,-14.15 -6.39,-13.55 -4.75,-9.66 -2.18,-11.78 -0.76,-12.47 0.76,-12.90 2.37,-13.08">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="10.28" y="-13.15" incLanes="e19r_0 ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="13.15,-7.57 15.63,-10.98 14.42,-13.05 14.22,-13.89 14.16,-14.78 14.17,-15.86 14.17,-17.34 7.56,-19.31 7.28,-17.85 6.89,-17.37 6.35,-17.06 5.64,-16.92 4.77,-16.95 2.97,-13.00 5.25,-12.96 7.30,-12.58 9.11,-11.85 10.69,-10.77 12.04,-9.35">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="15.85" y="-6.70" incLanes="ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="14.78,-0.38 18.83,-1.60 19.09,-2.74 19.37,-3.06 19.76,-3.22 20.24,-3.22 20.83,-3.05 21.01,-7.75 18.79,-8.52 17.98,-8.81 17.27,-9.20 16.55,-9.83 15.73,-10.84 12.13,-8.99 13.68,-6.83 14.21,-5.46 14.58,-3.93 14.77,-2.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":j16_4_0" type="internal" x="57.59" y="11.80" incLanes=":j16_1_0 e33r_0" intLanes=":j16_2_0 :j16_3_0"/>

    <connection from="e0" to="e22r" fromLane="0" toLane="0" shape="-18.09,37.23 -17.91,36.77 -17.72,36.32 -17.54,35.86 -17.35,35.41 -17.17,34.95 -16.99,34.50 -16.81,34.05 -16.62,33.59 -16.44,33.14 -16.26,32.69 -16.08,32.23 -15.90,31.78 -15.71,31.33 -15.53,30.88 -15.35,30.42 -15.17,29.97 -14.99,29.52 -14.80,29.06 -14.62,28.61 -14.44,28.16 -14.26,27.71 -14.08,27.25 -13.90,26.80 -13.72,26.34 -13.53,25.89 -13.35,25.43 -13.17,24.98 -12.98,24.52" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e10r" to="ring4_5" fromLane="0" toLane="0" speed="4.25" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e12r" to="ring2_3" fromLane="0" toLane="0" speed="4.65" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e13r" to="e40r" fromLane="0" toLane="0" speed="9.16" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e15r" to="e25" fromLane="0" toLane="0" speed="6.36" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e10r" fromLane="0" toLane="0" speed="6.65" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e19r" to="ring5_6" fromLane="0" toLane="0" speed="4.88" via=":ring5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e22r" to="e12r" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e25" to="ring0_1" fromLane="0" toLane="0" speed="4.37" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e27r" to="e0r" fromLane="0" toLane="0" speed="8.98" shape="-7.38,26.92 -7.68,27.31 -7.98,27.70 -8.28,28.09 -8.58,28.49 -8.87,28.88 -9.16,29.28 -9.45,29.68 -9.73,30.08 -10.01,30.49 -10.28,30.90 -10.55,31.31 -10.81,31.72 -11.06,32.14 -11.31,32.57 -11.55,32.99 -11.78,33.43 -12.00,33.86 -12.22,34.30 -12.43,34.75 -12.64,35.19 -12.84,35.64 -13.03,36.09 -13.23,36.54 -13.42,37.00 -13.60,37.45 -13.79,37.91 -13.98,38.37 -14.16,38.83" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e30" to="e19r" fromLane="0" toLane="0" speed="10.97" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e32" to="e35" fromLane="0" toLane="0" speed="6.60" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e33r" to="e9r" fromLane="0" toLane="0" speed="3.57" shape="36.81,-1.06 37.27,-0.89 37.73,-0.72 38.19,-0.55 38.65,-0.37 39.11,-0.19 39.57,0.00 40.02,0.18 40.47,0.38 40.92,0.59 41.36,0.79 41.81,1.01 42.25,1.22 42.69,1.43 43.13,1.65 43.58,1.86 44.02,2.08 44.46,2.29 44.90,2.51 45.34,2.73 45.76,2.97 46.17,3.22 46.58,3.48 46.98,3.75 47.37,4.03 47.75,4.33 48.12,4.63 48.48,4.95 48.84,5.28 49.19,5.62 49.53,5.95 49.89,6.26 50.26,6.55 50.64,6.80 51.04,7.02 51.45,7.22 51.87,7.37 52.30,7.50 52.74,7.59 53.19,7.64 53.66,7.65 54.11,7.59 54.56,7.48 54.99,7.33 55.40,7.15 55.79,6.93 56.17,6.68 56.53,6.40 56.86,6.09 57.18,5.76 57.48,5.39 57.77,5.00 58.03,4.59 58.29,4.16 58.54,3.73 58.79,3.30 59.06,2.88 59.33,2.47 59.62,2.07 59.92,1.68 60.23,1.30 60.55,0.93" via=":j16_2_0" dir="r" state="M"/>
    <connection from="e33r" to="e36r" fromLane="0" toLane="0" speed="11.36" shape="36.81,-1.06 37.27,-0.89 37.74,-0.71 38.20,-0.54 38.66,-0.36 39.11,-0.18 39.57,0.01 40.02,0.20 40.47,0.40 40.91,0.60 41.36,0.81 41.80,1.02 42.24,1.24 42.69,1.45 43.13,1.67 43.57,1.88 44.01,2.10 44.45,2.31 44.90,2.53 45.34,2.74 45.78,2.95 46.23,3.15 46.68,3.35 47.13,3.55 47.58,3.75 48.03,3.94 48.48,4.14 48.94,4.33 49.39,4.52 49.84,4.70 50.30,4.89 50.75,5.08 51.21,5.26 51.67,5.44 52.12,5.63 52.58,5.81 53.04,5.99 53.49,6.17 53.95,6.35 54.41,6.53 54.86,6.72 55.32,6.90 55.78,7.08 56.23,7.26 56.69,7.44 57.15,7.63 57.60,7.81 58.06,7.99 58.52,8.17 58.97,8.35 59.43,8.54 59.89,8.72 60.34,8.90 60.80,9.09 61.26,9.27 61.72,9.46 62.18,9.64" via=":j16_3_0" dir="s" state="M"/>
    <connection from="e36" to="e15r" fromLane="0" toLane="0" speed="10.32" shape="60.27,14.41 59.81,14.22 59.34,14.04 58.88,13.85 58.42,13.66 57.96,13.48 57.49,13.29 57.03,13.11 56.57,12.92 56.11,12.73 55.64,12.55 55.18,12.36 54.72,12.17 54.26,11.99 53.79,11.80 53.33,11.61 52.87,11.43 52.41,11.24 51.94,11.05 51.48,10.87 51.02,10.68 50.56,10.49 50.10,10.30 49.64,10.11 49.17,9.92 48.71,9.73 48.25,9.54 47.79,9.35 47.33,9.16 46.87,8.97 46.41,8.77 45.95,8.58 45.50,8.38 45.04,8.19 44.58,7.99 44.12,7.80 43.66,7.61 43.20,7.41 42.74,7.22 42.28,7.04 41.81,6.85 41.35,6.67 40.88,6.50 40.42,6.32 39.95,6.16 39.48,5.99 39.00,5.84 38.53,5.69 38.05,5.54 37.57,5.41 37.09,5.28 36.61,5.15 36.13,5.03 35.64,4.92" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e36" to="e9r" fromLane="0" toLane="0" speed="4.10" shape="60.27,14.41 59.86,14.15 59.46,13.88 59.08,13.59 58.73,13.27 58.40,12.94 58.10,12.58 57.83,12.20 57.59,11.80 57.40,11.38 57.24,10.94 57.11,10.49 57.01,10.02 56.94,9.55 56.91,9.07 56.90,8.59 56.91,8.11 56.96,7.62 57.03,7.14 57.12,6.66 57.23,6.19 57.37,5.72 57.52,5.26 57.69,4.80 57.88,4.36 58.10,3.93 58.33,3.51 58.59,3.10 58.88,2.71 59.18,2.33 59.50,1.96 59.84,1.61 60.19,1.26 60.55,0.93" via=":j16_1_0" dir="l" state="m"/>
    <connection from="e38r" to="e27r" fromLane="0" toLane="0" speed="5.37" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e40r" to="e33r" fromLane="0" toLane="0" speed="11.66" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e9r" to="e7r" fromLane="0" toLane="0" speed="4.51" via=":j2_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e38r" fromLane="0" toLane="0" speed="4.44" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="6.06" shape="6.62,11.52 6.14,11.63 5.66,11.72 5.17,11.80 4.68,11.86 4.19,11.90 3.70,11.92 3.21,11.92 2.72,11.91 2.22,11.88 1.73,11.83 1.25,11.76 0.76,11.68 0.28,11.57 -0.20,11.45 -0.67,11.31 -1.14,11.16 -1.60,10.99 -2.05,10.80 -2.50,10.59 -2.94,10.37" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="6.20" shape="-3.37,10.12 -3.78,9.87 -4.19,9.61 -4.58,9.33 -4.97,9.04 -5.34,8.73 -5.70,8.41 -6.05,8.08 -6.39,7.73 -6.72,7.38 -7.03,7.01 -7.33,6.63 -7.61,6.24 -7.89,5.85 -8.14,5.44 -8.39,5.02 -8.61,4.59 -8.82,4.16 -9.02,3.72" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e32" fromLane="0" toLane="0" speed="4.92" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="5.93" shape="-9.91,-3.99 -9.81,-4.46 -9.70,-4.92 -9.57,-5.37 -9.43,-5.83 -9.27,-6.27 -9.09,-6.72 -8.90,-7.15 -8.70,-7.58 -8.48,-8.00 -8.24,-8.41 -7.99,-8.81 -7.73,-9.21 -7.45,-9.59 -7.16,-9.97 -6.85,-10.33 -6.54,-10.69 -6.21,-11.03 -5.87,-11.36 -5.51,-11.67 -5.15,-11.98" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="5.99" shape="-5.00,-12.11 -4.61,-12.41 -4.21,-12.69 -3.81,-12.96 -3.39,-13.21 -2.96,-13.45 -2.52,-13.67 -2.08,-13.88 -1.63,-14.07 -1.17,-14.24 -0.71,-14.40 -0.24,-14.54 0.23,-14.67 0.71,-14.77 1.19,-14.86 1.68,-14.93 2.16,-14.99 2.65,-15.02 3.14,-15.04 3.63,-15.04" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" speed="6.28" shape="3.90,-15.03 4.40,-15.00 4.89,-14.95 5.38,-14.89 5.87,-14.80 6.35,-14.70 6.84,-14.58 7.31,-14.44 7.78,-14.29 8.25,-14.12 8.71,-13.93 9.16,-13.72 9.60,-13.50 10.04,-13.26 10.46,-13.01 10.88,-12.74 11.28,-12.45 11.68,-12.15 12.06,-11.84 12.43,-11.51 12.79,-11.17 13.14,-10.82 13.47,-10.45 13.79,-10.07 14.10,-9.68" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="e13r" fromLane="0" toLane="0" speed="4.29" via=":ring6_0_0" dir="r" state="M"/>
    <connection from="ring5_6" to="ring6_0" fromLane="0" toLane="0" speed="6.28" shape="14.22,-9.51 14.49,-9.12 14.76,-8.72 15.00,-8.31 15.23,-7.89 15.45,-7.47 15.65,-7.03 15.84,-6.59 16.01,-6.15 16.16,-5.70 16.30,-5.24 16.42,-4.78 16.53,-4.31 16.62,-3.84 16.69,-3.37 16.75,-2.90 16.79,-2.42 16.81,-1.94 16.81,-1.47 16.80,-0.99" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_0" to="ring0_1" fromLane="0" toLane="0" speed="6.14" shape="16.80,-0.89 16.77,-0.41 16.72,0.06 16.66,0.53 16.57,1.00 16.48,1.47 16.36,1.93 16.23,2.39 16.08,2.84 15.92,3.29 15.74,3.73 15.55,4.17 15.34,4.59 15.12,5.01 14.88,5.43 14.62,5.83 14.36,6.22 14.07,6.61 13.78,6.98 13.47,7.35 13.15,7.70" via=":ring0_1_0" dir="s" state="M"/>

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
