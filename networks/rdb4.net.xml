<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T18:41:36.604295+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rdb4.nod.xml"/>
        <edge-files value="rdb4.edg.xml"/>
        <connection-files value="rdb4.con.xml"/>
    </input>

    <output>
        <output-file value="rdb4.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-42.22,-74.67,76.68,73.55" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.42175972920298 +lon_0=10.83009199220038 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.85" length="3.01" width="3.16" shape="61.75,7.16,0.14 58.76,6.78,0.14"/>
    </edge>
    <edge id=":j1_1" function="internal">
        <lane id=":j1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="3.50" shape="59.00,3.46,0.14 61.98,3.67,0.14"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="2.42" shape="35.76,5.09 33.35,4.96"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.49" length="2.22" width="3.75" shape="29.76,5.58 29.60,5.64 29.47,5.69 29.34,5.74 29.23,5.80 29.14,5.85 29.05,5.90 28.97,5.95 28.89,6.00 28.82,6.05 28.75,6.10 28.67,6.16 28.60,6.21 28.52,6.27 28.44,6.33 28.35,6.40 28.25,6.47 28.13,6.54 28.01,6.62 27.86,6.70"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.82" length="3.01" width="3.42" shape="43.29,5.38,0.14 40.28,5.31,0.14"/>
    </edge>
    <edge id=":j3_1" function="internal">
        <lane id=":j3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="3.50" shape="40.51,1.86,0.14 43.49,2.06,0.14"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.59" width="3.46" shape="37.54,5.17,0.14 35.96,5.10"/>
    </edge>
    <edge id=":j4_1" function="internal">
        <lane id=":j4_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.26" length="3.04" width="3.50" shape="34.73,1.46 34.95,1.49,0.01 35.15,1.53,0.02 35.34,1.55,0.03 35.50,1.58,0.04 35.66,1.60,0.04 35.80,1.61,0.05 35.93,1.63,0.06 36.05,1.64,0.06 36.17,1.65,0.07 36.29,1.66,0.07 36.41,1.66,0.08 36.54,1.67,0.08 36.67,1.67,0.09 36.81,1.68,0.10 36.97,1.68,0.10 37.14,1.69,0.11 37.32,1.70,0.12 37.53,1.70,0.13 37.75,1.72,0.14"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.25" length="11.25" width="2.98" shape="3.66,26.87 3.45,27.31 3.24,27.76 3.03,28.20 2.83,28.65 2.64,29.10 2.45,29.55 2.26,30.00 2.08,30.45 1.91,30.91 1.74,31.36 1.57,31.82 1.41,32.28 1.25,32.74 1.10,33.21 0.95,33.67 0.81,34.14 0.67,34.60 0.53,35.07 0.40,35.54 0.26,36.01 0.13,36.49 0.01,36.96 -0.12,37.44"/>
    </edge>
    <edge id=":j7_1" function="internal">
        <lane id=":j7_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.54" length="10.07" width="3.75" shape="-3.25,36.60 -3.12,36.13 -2.99,35.66 -2.87,35.19 -2.75,34.72 -2.64,34.26 -2.53,33.79 -2.43,33.32 -2.34,32.85 -2.25,32.39 -2.17,31.92 -2.11,31.44 -2.05,30.97 -2.00,30.50 -1.97,30.02 -1.94,29.55 -1.94,29.07 -1.94,28.59 -1.95,28.11 -1.98,27.63 -2.01,27.15 -2.06,26.67"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.11" length="8.37" width="3.61" shape="8.00,-30.19 7.95,-29.69 7.91,-29.20 7.87,-28.70 7.83,-28.20 7.80,-27.71 7.79,-27.21 7.78,-26.72 7.79,-26.23 7.81,-25.74 7.85,-25.25 7.91,-24.76 8.00,-24.28 8.10,-23.81 8.22,-23.34 8.36,-22.87 8.52,-22.41 8.70,-21.95"/>
    </edge>
    <edge id=":j8_1" function="internal">
        <lane id=":j8_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.45" length="8.14" width="3.50" shape="2.84,-22.48 3.02,-22.93 3.18,-23.38 3.34,-23.84 3.49,-24.29 3.63,-24.75 3.75,-25.21 3.87,-25.67 3.97,-26.13 4.06,-26.60 4.14,-27.07 4.21,-27.54 4.28,-28.01 4.33,-28.48 4.38,-28.96 4.43,-29.44 4.47,-29.93 4.50,-30.41"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.76" length="8.12" width="3.30" shape="-21.57,3.33 -22.04,3.21 -22.50,3.10 -22.97,2.99 -23.43,2.88 -23.89,2.79 -24.36,2.69 -24.82,2.61 -25.29,2.54 -25.76,2.48 -26.23,2.42 -26.71,2.37 -27.18,2.32 -27.66,2.28 -28.14,2.23 -28.62,2.20 -29.10,2.16 -29.58,2.13"/>
    </edge>
    <edge id=":j9_1" function="internal">
        <lane id=":j9_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.18" length="9.44" width="3.50" shape="-29.40,-0.94 -28.90,-0.93 -28.40,-0.92 -27.90,-0.91 -27.41,-0.91 -26.91,-0.91 -26.41,-0.92 -25.91,-0.94 -25.42,-0.96 -24.92,-0.99 -24.43,-1.02 -23.93,-1.07 -23.44,-1.13 -22.95,-1.20 -22.47,-1.30 -21.99,-1.40 -21.50,-1.52 -21.03,-1.66 -20.55,-1.80 -20.08,-1.96"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.50" length="10.02" width="3.75" shape="27.69,6.80 27.04,7.16 26.45,7.49 25.92,7.78 25.43,8.05 24.99,8.31 24.58,8.54 24.20,8.77 23.85,9.00 23.52,9.23 23.20,9.47 22.89,9.73 22.59,10.01 22.28,10.32 21.96,10.66 21.63,11.04 21.27,11.46 20.90,11.93 20.49,12.46 20.05,13.06"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="7.34" length="12.00" width="3.75" shape="23.60,1.81 23.60,2.29 23.59,2.77 23.57,3.25 23.53,3.73 23.48,4.21 23.42,4.68 23.35,5.16 23.26,5.63 23.17,6.10 23.06,6.57 22.94,7.03 22.80,7.50 22.66,7.95 22.50,8.41 22.33,8.86 22.16,9.30 21.96,9.74 21.76,10.18 21.55,10.61 21.33,11.03 21.09,11.45 20.85,11.86 20.59,12.27 20.33,12.67 20.05,13.06"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.48" length="10.02" width="3.75" shape="10.88,19.87 10.20,20.13 9.59,20.38 9.04,20.62 8.54,20.86 8.09,21.09 7.69,21.32 7.32,21.57 6.99,21.82 6.68,22.09 6.39,22.37 6.12,22.68 5.86,23.02 5.61,23.39 5.35,23.79 5.09,24.24 4.82,24.72 4.52,25.26 4.21,25.84 3.87,26.48"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="6.08" length="9.20" width="3.75" shape="10.88,19.87 10.42,20.02 9.96,20.16 9.49,20.29 9.02,20.41 8.55,20.51 8.08,20.60 7.60,20.68 7.12,20.75 6.64,20.81 6.16,20.85 5.67,20.88 5.19,20.90 4.70,20.90 4.22,20.89 3.74,20.87 3.25,20.84 2.77,20.80 2.29,20.74 1.81,20.67"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="6.94" length="9.50" width="3.75" shape="1.67,20.63 1.20,20.54 0.74,20.44 0.28,20.33 -0.18,20.21 -0.64,20.08 -1.09,19.93 -1.54,19.78 -1.99,19.61 -2.43,19.43 -2.86,19.24 -3.29,19.04 -3.72,18.83 -4.14,18.61 -4.55,18.37 -4.96,18.13 -5.36,17.87 -5.76,17.61 -6.14,17.34 -6.53,17.05 -6.90,16.76"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.77" length="9.59" width="3.75" shape="-2.41,24.93 -2.57,24.24 -2.71,23.62 -2.85,23.05 -2.98,22.54 -3.10,22.06 -3.23,21.62 -3.37,21.22 -3.51,20.84 -3.67,20.49 -3.85,20.14 -4.04,19.81 -4.27,19.48 -4.52,19.14 -4.81,18.80 -5.13,18.44 -5.50,18.07 -5.92,17.66 -6.38,17.23 -6.90,16.76"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.67" length="9.11" width="3.75" shape="-12.41,9.43 -12.57,9.04 -12.74,8.66 -12.94,8.29 -13.17,7.93 -13.41,7.58 -13.68,7.25 -13.97,6.92 -14.29,6.61 -14.63,6.31 -14.99,6.02 -15.37,5.74 -15.78,5.48 -16.20,5.22 -16.66,4.98 -17.13,4.75 -17.63,4.53 -18.15,4.32 -18.69,4.12 -19.25,3.94"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="7.25" length="9.14" width="3.75" shape="-12.41,9.43 -12.59,8.99 -12.76,8.54 -12.92,8.08 -13.07,7.62 -13.20,7.16 -13.33,6.70 -13.44,6.23 -13.54,5.76 -13.62,5.29 -13.70,4.81 -13.76,4.34 -13.81,3.86 -13.85,3.38 -13.88,2.90 -13.89,2.42 -13.89,1.94 -13.88,1.46 -13.86,0.98 -13.82,0.50"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.13" length="12.54" width="3.75" shape="-17.74,-3.11 -17.07,-3.50 -16.46,-3.89 -15.88,-4.28 -15.34,-4.67 -14.83,-5.07 -14.34,-5.46 -13.88,-5.86 -13.43,-6.27 -13.00,-6.68 -12.57,-7.09 -12.15,-7.52 -11.72,-7.95 -11.28,-8.39 -10.84,-8.84 -10.37,-9.30 -9.89,-9.77 -9.38,-10.26 -8.84,-10.75 -8.27,-11.27"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="6.98" length="13.07" width="3.75" shape="-13.80,0.28 -13.73,-0.31 -13.66,-0.80 -13.58,-1.29 -13.48,-1.78 -13.37,-2.27 -13.25,-2.75 -13.11,-3.23 -12.96,-3.71 -12.80,-4.18 -12.63,-4.65 -12.44,-5.11 -12.24,-5.57 -12.03,-6.02 -11.81,-6.47 -11.58,-6.91 -11.33,-7.34 -11.07,-7.77 -10.80,-8.19 -10.52,-8.60 -10.23,-9.01 -9.93,-9.41 -9.62,-9.80 -9.30,-10.18 -8.96,-10.55 -8.62,-10.92 -8.27,-11.27"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.60" length="9.90" width="3.75" shape="-3.41,-14.70 -2.78,-15.06 -2.22,-15.39 -1.72,-15.71 -1.28,-16.01 -0.89,-16.31 -0.54,-16.61 -0.23,-16.90 0.05,-17.20 0.30,-17.51 0.53,-17.84 0.75,-18.18 0.96,-18.55 1.16,-18.95 1.37,-19.37 1.59,-19.84 1.82,-20.34 2.08,-20.89 2.36,-21.49 2.68,-22.14"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="6.74" length="9.34" width="3.75" shape="-3.41,-14.70 -2.97,-14.91 -2.52,-15.11 -2.06,-15.30 -1.60,-15.47 -1.14,-15.63 -0.67,-15.78 -0.20,-15.92 0.28,-16.05 0.76,-16.16 1.24,-16.26 1.72,-16.35 2.21,-16.42 2.70,-16.49 3.18,-16.54 3.67,-16.57 4.17,-16.60 4.66,-16.61 5.15,-16.60 5.64,-16.59"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.23" length="12.78" width="3.75" shape="9.56,-20.50 9.97,-19.85 10.37,-19.23 10.78,-18.65 11.18,-18.10 11.58,-17.58 11.98,-17.08 12.39,-16.60 12.80,-16.13 13.22,-15.68 13.65,-15.24 14.09,-14.81 14.54,-14.37 15.00,-13.94 15.47,-13.50 15.97,-13.04 16.47,-12.58 17.00,-12.10 17.55,-11.60 18.12,-11.08"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="6.95" length="13.47" width="3.75" shape="6.12,-16.54 6.68,-16.49 7.18,-16.43 7.67,-16.37 8.16,-16.29 8.65,-16.19 9.13,-16.08 9.61,-15.97 10.09,-15.83 10.56,-15.69 11.04,-15.53 11.50,-15.36 11.96,-15.18 12.42,-14.99 12.87,-14.78 13.32,-14.56 13.76,-14.33 14.19,-14.09 14.62,-13.84 15.04,-13.57 15.45,-13.30 15.86,-13.01 16.25,-12.72 16.64,-12.41 17.03,-12.09 17.40,-11.76 17.76,-11.43 18.12,-11.08"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.94" length="13.89" width="3.50" shape="18.86,-10.26 19.36,-9.66 19.85,-9.06 20.31,-8.46 20.76,-7.86 21.20,-7.26 21.63,-6.67 22.05,-6.08 22.48,-5.50 22.91,-4.94 23.35,-4.39 23.81,-3.85 24.28,-3.33 24.77,-2.83 25.29,-2.35 25.83,-1.90 26.41,-1.47 27.02,-1.07 27.67,-0.70 28.37,-0.37"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="6.25" length="13.05" width="3.75" shape="18.86,-10.26 19.18,-9.90 19.48,-9.52 19.78,-9.14 20.07,-8.76 20.35,-8.36 20.61,-7.96 20.87,-7.55 21.12,-7.14 21.35,-6.71 21.58,-6.29 21.79,-5.85 21.99,-5.41 22.18,-4.97 22.36,-4.52 22.53,-4.07 22.69,-3.61 22.83,-3.15 22.97,-2.69 23.09,-2.22 23.19,-1.75 23.29,-1.27 23.38,-0.80 23.45,-0.32 23.51,0.16 23.55,0.64 23.59,1.13 23.61,1.61"/>
    </edge>

    <edge id="e0r" from="j7" to="ring2" priority="1" spreadType="center" shape="-2.06,26.67 -2.15,26.19 -2.24,25.70 -2.34,25.22 -2.45,24.75 -2.58,24.28 -2.70,23.81 -2.81,23.34 -2.91,22.87 -2.99,22.41 -3.06,21.94 -3.11,21.48 -3.14,21.02 -3.15,20.55 -3.14,20.09 -3.11,19.62 -3.05,19.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.78" width="3.75" customShape="1" shape="-2.06,26.67 -2.15,26.19 -2.24,25.70 -2.34,25.22 -2.41,24.93"/>
    </edge>
    <edge id="e10" from="j9" to="j2" priority="1" shape="-29.48,0.48,0.12 -38.31,-0.04,0.12 -42.22,-0.27,0.12">
        <lane id="e10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.76" width="3.30" shape="-29.58,2.13,0.12 -38.41,1.61,0.12 -42.32,1.38,0.12"/>
    </edge>
    <edge id="e10r" from="j2" to="j9" priority="1" shape="-42.22,-0.27,0.12 -38.31,-0.04,0.12 -29.48,0.48,0.12">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.76" width="2.85" shape="-42.14,-1.69,0.12 -38.23,-1.46,0.12 -29.40,-0.94,0.12"/>
    </edge>
    <edge id="e11" from="ring5" to="j8" priority="1" spreadType="center" shape="0.52,-16.11 0.54,-16.57 0.59,-17.02 0.67,-17.46 0.76,-17.90 0.87,-18.32 1.01,-18.75 1.16,-19.16 1.33,-19.57 1.52,-19.98 1.73,-20.39 1.95,-20.80 2.18,-21.21 2.41,-21.63 2.63,-22.05 2.84,-22.48">
        <lane id="e11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.38" width="3.75" customShape="1" shape="2.68,-22.14 2.84,-22.48"/>
    </edge>
    <edge id="e12" from="j0" to="j7" priority="1" shape="-11.59,73.55,0.13 -10.31,69.16,0.13 -9.76,67.23,0.13 -9.35,65.79,0.13 -8.81,63.86,0.13 -8.54,62.90,0.13 -8.01,60.97,0.13 -3.74,45.18,0.13 -1.56,37.05,0.13">
        <lane id="e12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.82" width="3.50" shape="-13.27,73.06,0.13 -11.99,68.67,0.13 -11.44,66.75,0.13 -11.03,65.32,0.13 -10.50,63.39,0.13 -10.23,62.43,0.13 -9.70,60.51,0.13 -5.43,44.72,0.13 -3.25,36.60,0.13"/>
    </edge>
    <edge id="e12r" from="j7" to="j0" priority="1" shape="-1.56,37.05,0.13 -3.74,45.18,0.13 -8.01,60.97,0.13 -8.54,62.90,0.13 -8.81,63.86,0.13 -9.35,65.79,0.13 -9.76,67.23,0.13 -10.31,69.16,0.13 -11.59,73.55,0.13">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.89" width="2.98" shape="-0.12,37.44,0.13 -2.30,45.57,0.13 -6.57,61.36,0.13 -7.10,63.30,0.13 -7.38,64.26,0.13 -7.92,66.19,0.13 -8.33,67.64,0.13 -8.88,69.57,0.13 -10.16,73.97,0.13"/>
    </edge>
    <edge id="e17r" from="j5" to="j8" priority="1" shape="9.83,-74.67 9.63,-72.95 9.51,-71.96 9.35,-70.47 9.13,-68.48 8.97,-66.99 8.77,-65.00 8.62,-63.51 8.43,-61.51 8.24,-59.36 8.15,-58.37 8.02,-56.87 7.90,-55.38 7.78,-53.88 7.70,-52.89 7.62,-51.89 7.52,-50.39 7.41,-48.90 7.34,-47.90 7.22,-45.90 6.40,-32.75 6.25,-30.30">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.43" width="3.50" shape="11.57,-74.47 11.37,-72.74 11.25,-71.76 11.09,-70.28 10.87,-68.29 10.71,-66.81 10.51,-64.82 10.36,-63.34 10.17,-61.35 9.98,-59.20 9.89,-58.22 9.76,-56.72 9.64,-55.24 9.52,-53.74 9.44,-52.75 9.37,-51.76 9.27,-50.27 9.16,-48.77 9.09,-47.79 8.97,-45.79 8.15,-32.64 8.00,-30.19"/>
    </edge>
    <edge id="e20" from="j4" to="j10" priority="1" spreadType="center" shape="35.58,5.08 35.18,5.06">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.46" shape="35.96,5.10 35.76,5.09"/>
    </edge>
    <edge id="e20_to_e5r_0" from="j10" to="j11" priority="1" spreadType="center" shape="36.20,5.31 35.82,5.30 35.28,5.09 35.03,5.06 34.00,4.99 33.88,4.98 33.42,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.70,5.60 29.27,5.77 27.24,6.69">
        <lane id="e20_to_e5r_0_0" index="0" speed="13.89" length="3.66" shape="33.35,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.76,5.58"/>
    </edge>
    <edge id="e20r" from="ring7" to="j4" priority="1" spreadType="center" shape="23.19,-1.70 23.67,-1.67 24.14,-1.63 24.60,-1.56 25.07,-1.47 25.53,-1.37 25.98,-1.25 26.44,-1.12 26.89,-0.97 27.34,-0.80 27.78,-0.62 28.23,-0.43 28.68,-0.23 29.13,-0.05 29.59,0.13 30.05,0.29 30.52,0.45 30.98,0.59 31.45,0.73 31.93,0.86 32.40,0.99 32.88,1.10 33.35,1.20 33.84,1.30 34.32,1.39 34.80,1.47 35.29,1.54 35.78,1.61">
        <lane id="e20r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.63" width="3.50" shape="28.37,-0.37 28.68,-0.23 29.13,-0.05 29.59,0.13 30.05,0.29 30.52,0.45 30.98,0.59 31.45,0.73 31.93,0.86 32.40,0.99 32.88,1.10 33.35,1.20 33.84,1.30 34.32,1.39 34.73,1.46"/>
    </edge>
    <edge id="e23" from="ring1" to="j7" priority="1" spreadType="center" shape="6.39,20.82 6.29,21.28 6.17,21.74 6.03,22.18 5.88,22.63 5.70,23.06 5.52,23.49 5.32,23.92 5.10,24.34 4.88,24.76 4.64,25.18 4.38,25.59 4.13,26.01 3.89,26.44 3.66,26.87">
        <lane id="e23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.44" width="3.75" customShape="1" shape="3.87,26.48 3.66,26.87"/>
    </edge>
    <edge id="e24" from="j8" to="j5" priority="1" shape="6.25,-30.30 6.40,-32.75 7.22,-45.90 7.34,-47.90 7.41,-48.90 7.52,-50.39 7.62,-51.89 7.70,-52.89 7.78,-53.88 7.90,-55.38 8.02,-56.87 8.15,-58.37 8.24,-59.36 8.43,-61.51 8.62,-63.51 8.77,-65.00 8.97,-66.99 9.13,-68.48 9.35,-70.47 9.51,-71.96 9.63,-72.95 9.83,-74.67">
        <lane id="e24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.62" width="3.50" shape="4.50,-30.41 4.65,-32.86 5.47,-46.01 5.59,-48.01 5.66,-49.03 5.77,-50.51 5.87,-52.02 5.96,-53.03 6.04,-54.02 6.16,-55.52 6.28,-57.02 6.41,-58.52 6.50,-59.52 6.69,-61.67 6.88,-63.68 7.03,-65.18 7.23,-67.17 7.39,-68.67 7.61,-70.66 7.77,-72.16 7.89,-73.16 8.09,-74.87"/>
    </edge>
    <edge id="e25r" from="j8" to="ring6" priority="1" spreadType="center" shape="8.70,-21.95 8.94,-21.53 9.19,-21.11 9.44,-20.70 9.69,-20.29 9.93,-19.88 10.14,-19.47 10.34,-19.05 10.52,-18.63 10.68,-18.21 10.82,-17.77 10.94,-17.34 11.04,-16.89 11.12,-16.44 11.17,-15.97 11.20,-15.50">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.69" width="3.61" shape="8.70,-21.95 8.94,-21.53 9.19,-21.11 9.44,-20.70 9.56,-20.50"/>
    </edge>
    <edge id="e26" from="j6" to="j1" priority="1" shape="76.68,6.43,0.14 67.53,5.79,0.14 62.88,5.48,0.14 60.37,5.31,0.14">
        <lane id="e26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.84" width="3.50" shape="76.56,8.18,0.14 67.41,7.54,0.14 62.76,7.23,0.14 61.75,7.16,0.14"/>
    </edge>
    <edge id="e26r" from="j1" to="j6" priority="1" shape="60.37,5.31,0.14 62.88,5.48,0.14 67.53,5.79,0.14 76.68,6.43,0.14">
        <lane id="e26r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.85" width="3.50" shape="61.98,3.67,0.14 63.00,3.73,0.14 67.65,4.04,0.14 76.80,4.68,0.14"/>
    </edge>
    <edge id="e4r" from="j9" to="ring4" priority="1" spreadType="center" shape="-20.08,-1.96 -19.63,-2.15 -19.19,-2.36 -18.76,-2.57 -18.33,-2.79 -17.91,-3.01 -17.49,-3.25 -17.07,-3.47 -16.65,-3.68 -16.22,-3.86 -15.79,-4.03 -15.36,-4.19 -14.92,-4.32 -14.48,-4.43 -14.03,-4.52 -13.57,-4.60 -13.10,-4.64 -12.63,-4.67">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.61" width="3.50" shape="-20.08,-1.96 -19.63,-2.15 -19.19,-2.36 -18.76,-2.57 -18.33,-2.79 -17.91,-3.01 -17.74,-3.11"/>
    </edge>
    <edge id="e5r_0" from="j11" to="ring0" priority="1" spreadType="center" shape="35.04,3.46 34.58,3.64 34.11,3.83 33.65,4.01 33.19,4.20 32.73,4.38 32.26,4.57 31.80,4.75 31.34,4.94 30.89,5.14 30.43,5.33 29.98,5.54 29.53,5.76 29.09,5.98 28.65,6.21 28.22,6.45 27.80,6.70 27.38,6.96 26.95,7.20 26.52,7.43 26.10,7.64 25.66,7.83 25.22,8.01 24.78,8.16 24.33,8.29 23.87,8.40 23.41,8.48 22.93,8.54 22.45,8.58">
        <lane id="e5r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.75" customShape="1" shape="27.86,6.70 27.69,6.80"/>
    </edge>
    <edge id="e6" from="j1" to="j3" priority="1" shape="60.37,5.31,0.14 58.68,5.19,0.14 58.18,5.15,0.14 57.18,5.07,0.14 56.19,4.99,0.14 55.19,4.90,0.14 54.19,4.81,0.14 53.20,4.71,0.14 52.70,4.67,0.14 51.71,4.56,0.14 49.86,4.37,0.14 48.87,4.27,0.14 48.37,4.23,0.14 47.37,4.14,0.14 46.38,4.05,0.14 45.88,4.00,0.14 44.88,3.92,0.14 43.88,3.84,0.14 41.89,3.70,0.14">
        <lane id="e6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.53" width="3.16" shape="58.76,6.78,0.14 58.56,6.77,0.14 58.05,6.72,0.14 57.05,6.64,0.14 56.06,6.56,0.14 55.05,6.47,0.14 54.04,6.38,0.14 53.05,6.28,0.14 52.54,6.24,0.14 51.54,6.13,0.14 49.70,5.94,0.14 48.72,5.84,0.14 48.23,5.80,0.14 47.23,5.71,0.14 46.23,5.62,0.14 45.74,5.57,0.14 44.75,5.49,0.14 43.76,5.42,0.14 43.29,5.38,0.14"/>
    </edge>
    <edge id="e6r" from="j3" to="j1" priority="1" shape="41.89,3.70,0.14 43.88,3.84,0.14 44.88,3.92,0.14 45.88,4.00,0.14 46.38,4.05,0.14 47.37,4.14,0.14 48.37,4.23,0.14 48.87,4.27,0.14 49.86,4.37,0.14 51.71,4.56,0.14 52.70,4.67,0.14 53.20,4.71,0.14 54.19,4.81,0.14 55.19,4.90,0.14 56.19,4.99,0.14 57.18,5.07,0.14 58.18,5.15,0.14 58.68,5.19,0.14 60.37,5.31,0.14">
        <lane id="e6r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.57" width="3.50" shape="43.49,2.06,0.14 44.01,2.09,0.14 45.02,2.18,0.14 46.03,2.26,0.14 46.54,2.31,0.14 47.53,2.40,0.14 48.52,2.49,0.14 49.03,2.53,0.14 50.04,2.63,0.14 51.89,2.82,0.14 52.88,2.93,0.14 53.36,2.97,0.14 54.36,3.07,0.14 55.35,3.16,0.14 56.34,3.25,0.14 57.32,3.33,0.14 58.32,3.41,0.14 58.81,3.44,0.14 59.00,3.46,0.14"/>
    </edge>
    <edge id="e8" from="j3" to="j4" priority="1" shape="41.89,3.70,0.14 40.15,3.59,0.14 39.65,3.56,0.14 39.15,3.53,0.14 37.80,3.47,0.14 36.80,3.42,0.14">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.74" width="3.42" shape="40.28,5.31,0.14 40.04,5.30,0.14 39.55,5.27,0.14 39.07,5.24,0.14 37.72,5.18,0.14 37.54,5.17,0.14"/>
    </edge>
    <edge id="e8r" from="j4" to="j3" priority="1" shape="36.80,3.42,0.14 37.80,3.47,0.14 39.15,3.53,0.14 39.65,3.56,0.14 40.15,3.59,0.14 41.89,3.70,0.14">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.76" width="3.50" shape="37.75,1.72,0.14 37.88,1.72,0.14 39.24,1.78,0.14 39.75,1.81,0.14 40.26,1.84,0.14 40.51,1.86,0.14"/>
    </edge>
    <edge id="e9" from="ring3" to="j9" priority="1" spreadType="center" shape="-13.62,5.45 -14.09,5.40 -14.55,5.34 -15.01,5.25 -15.46,5.16 -15.91,5.05 -16.36,4.93 -16.80,4.79 -17.25,4.65 -17.69,4.50 -18.13,4.34 -18.57,4.17 -19.02,4.01 -19.47,3.87 -19.93,3.74 -20.39,3.61 -20.85,3.50 -21.32,3.39 -21.78,3.29 -22.26,3.18 -22.73,3.09 -23.20,2.99 -23.68,2.89">
        <lane id="e9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.39" width="3.75" customShape="1" shape="-19.25,3.94 -19.47,3.87 -19.93,3.74 -20.39,3.61 -20.85,3.50 -21.32,3.39 -21.57,3.33"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="22.45,8.58 21.60,10.54 20.54,12.39 19.27,14.10 17.82,15.66 16.21,17.05 14.44,18.24 12.55,19.23 10.56,19.99 8.50,20.53 6.39,20.82">
        <lane id="ring0_1_0" index="0" speed="8.33" length="11.62" width="3.75" customShape="1" shape="20.05,13.06 19.27,14.10 17.82,15.66 16.21,17.05 14.44,18.24 12.55,19.23 10.88,19.87"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="6.39,20.82 3.97,20.87 1.56,20.60 -0.79,20.02 -3.05,19.15">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.14" width="3.75" customShape="1" shape="1.81,20.67 1.67,20.63"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-3.05,19.15 -5.03,18.08 -6.86,16.79 -8.53,15.28 -10.01,13.59 -11.27,11.73 -12.30,9.74 -13.09,7.63 -13.62,5.45">
        <lane id="ring2_3_0" index="0" speed="8.33" length="9.26" width="3.75" customShape="1" shape="-6.90,16.76 -8.53,15.28 -10.01,13.59 -11.27,11.73 -12.30,9.74 -12.41,9.43"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-13.62,5.45 -13.87,3.41 -13.90,1.35 -13.70,-0.70 -13.27,-2.71 -12.63,-4.67">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.31" width="3.75" customShape="1" shape="-13.82,0.50 -13.79,0.19"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-12.63,-4.67 -11.80,-6.50 -10.78,-8.24 -9.58,-9.85 -8.21,-11.33 -6.69,-12.65 -5.04,-13.80 -3.27,-14.77 -1.41,-15.54 0.52,-16.11">
        <lane id="ring4_5_0" index="0" speed="8.33" length="5.97" width="3.75" customShape="1" shape="-8.27,-11.27 -6.69,-12.65 -5.04,-13.80 -3.41,-14.70"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="0.52,-16.11 2.66,-16.48 4.82,-16.61 6.98,-16.49 9.12,-16.12 11.20,-15.50">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.55" width="3.75" customShape="1" shape="5.64,-16.59 6.19,-16.53"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="11.20,-15.50 13.15,-14.67 14.99,-13.62 16.71,-12.38 18.27,-10.94 19.66,-9.34 20.86,-7.60 21.86,-5.72 22.64,-3.75 23.19,-1.70">
        <lane id="ring6_7_0" index="0" speed="8.33" length="1.11" width="3.75" customShape="1" shape="18.12,-11.08 18.27,-10.94 18.86,-10.26"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="23.19,-1.70 23.50,0.36 23.59,2.45 23.43,4.53 23.05,6.58 22.45,8.58">
        <lane id="ring7_0_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="23.61,1.61 23.60,1.81"/>
    </edge>

    <junction id="j0" type="dead_end" x="-11.59" y="73.55" z="0.13" incLanes="e12r_0" intLanes="" shape="-11.59,73.55,0.13 -8.73,74.38,0.13 -11.59,73.55,0.13"/>
    <junction id="j1" type="priority" x="60.37" y="5.31" z="0.14" incLanes="e26_0 e6r_0" intLanes=":j1_0_0 :j1_1_0" shape="61.63,8.90,0.14 62.10,1.92,0.14 59.13,1.71,0.14 58.65,8.36,0.14 59.76,8.52,0.14 60.52,8.74,0.14 60.99,8.83,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="35.18" y="5.06" incLanes="e20_0" intLanes=":j10_0_0" shape="37.09,6.89 37.27,3.43 33.39,3.36 33.32,6.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="27.24" y="6.69" incLanes="e20_to_e5r_0_0" intLanes=":j11_0_0" shape="30.42,7.04 29.10,4.12 26.39,5.37 28.08,8.74">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j2" type="dead_end" x="-42.22" y="-0.27" z="0.12" incLanes="e10_0" intLanes="" shape="-42.22,-0.27,0.12 -42.41,3.02,0.12 -42.22,-0.27,0.12"/>
    <junction id="j3" type="priority" x="41.89" y="3.70" z="0.14" incLanes="e6_0 e8r_0" intLanes=":j3_0_0 :j3_1_0" shape="43.20,6.96,0.14 43.60,0.32,0.14 40.62,0.11,0.14 40.17,7.02,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j4" type="priority" x="36.77" y="3.42" z="0.14" incLanes="e8_0 e20r_0" intLanes=":j4_0_0 :j4_1_0" shape="37.44,6.88,0.14 37.86,-0.03,0.14 36.79,-0.07,0.14 36.38,-0.09,0.14 35.97,-0.13,0.14 35.48,-0.20,0.14 34.82,-0.30,0.14 34.46,6.76,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j5" type="dead_end" x="9.83" y="-74.67" z="0.06" incLanes="e24_0" intLanes="" shape="9.83,-74.67,0.06 6.35,-75.07,0.06 9.83,-74.67,0.06"/>
    <junction id="j6" type="dead_end" x="76.68" y="6.43" z="0.14" incLanes="e26r_0" intLanes="" shape="76.68,6.43,0.14 76.92,2.94,0.14 76.68,6.43,0.14"/>
    <junction id="j7" type="priority" x="0.11" y="31.49" z="0.14" incLanes="e23_0 e12_0" intLanes=":j7_0_0 :j7_1_0" shape="5.31,27.75,0.14 2.01,25.99,0.14 1.01,27.43,0.14 0.60,27.65,0.14 0.27,27.54,0.14 -0.01,27.10,0.14 -0.22,26.32,0.14 -3.90,27.02,0.14 -3.53,30.40,0.14 -3.66,31.61,0.14 -3.95,32.81,0.14 -4.39,34.24,0.14 -4.94,36.14,0.14 1.32,37.82,0.14 1.92,35.59,0.14 2.41,33.95,0.14 2.88,32.62,0.14 3.45,31.32,0.14 4.23,29.80,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="5.87" y="-26.03" z="0.06" incLanes="e17r_0 e11_0" intLanes=":j8_0_0 :j8_1_0" shape="7.13,-21.05,0.06 10.27,-22.85,0.06 9.28,-25.32,0.06 9.25,-26.29,0.06 9.38,-27.30,0.06 9.58,-28.51,0.06 9.74,-30.09,0.06 2.76,-30.51,0.06 2.60,-27.74,0.06 2.48,-26.77,0.06 2.24,-25.83,0.06 1.82,-24.73,0.06 1.16,-23.30,0.06 4.52,-21.66,0.06 5.28,-22.54,0.06 5.70,-22.57,0.06 6.15,-22.34,0.06 6.63,-21.83,0.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-24.47" y="0.66" z="0.12" incLanes="e9_0 e10r_0" intLanes=":j9_0_0 :j9_1_0" shape="-22.01,5.15,0.12 -21.13,1.51,0.12 -21.69,1.12,0.12 -21.54,0.84,0.12 -21.11,0.50,0.12 -20.40,0.11,0.12 -19.40,-0.35,0.12 -20.76,-3.57,0.12 -23.79,-2.46,0.12 -24.91,-2.25,0.12 -26.06,-2.19,0.12 -27.46,-2.25,0.12 -29.31,-2.37,0.12 -29.67,3.77,0.12 -26.80,4.03,0.12 -25.80,4.21,0.12 -24.81,4.44,0.12 -23.62,4.75,0.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="22.45" y="8.58" incLanes="e5r_0_0 ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="29.29,8.00 27.29,4.82 25.56,0.32 21.81,0.13 18.41,12.11 21.68,14.00 22.95,12.37 23.99,11.24 24.98,10.43 26.08,9.74">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="6.39" y="20.82" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="11.30,21.71 10.45,18.02 1.96,18.77 1.01,22.39 2.27,25.50 5.47,27.47 6.99,24.69 7.67,23.78 8.52,23.05 9.68,22.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-3.05" y="19.15" incLanes="ring1_2_0 e0r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="1.33,22.48 2.29,18.85 -5.80,15.22 -7.99,18.29 -5.91,20.45 -5.34,21.38 -4.95,22.41 -4.61,23.71 -4.22,25.43 -0.60,24.43">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-13.62" y="5.45" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-14.17,10.07 -10.65,8.80 -11.70,5.88 -11.98,4.82 -12.11,3.75 -12.10,2.44 -11.95,0.68 -15.69,0.31 -16.13,1.71 -16.55,2.12 -17.11,2.33 -17.80,2.35 -18.62,2.17 -19.89,5.70 -17.18,6.83 -16.13,7.52 -15.28,8.29 -14.62,9.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-12.63" y="-4.67" incLanes="e4r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="-6.57,-10.27 -9.93,-12.24 -11.45,-10.51 -12.55,-9.17 -13.48,-8.09 -14.51,-7.13 -15.88,-6.15 -17.90,-5.01 -17.57,-1.21 -16.38,-1.57 -16.01,-1.44 -15.76,-1.12 -15.65,-0.61 -15.67,0.10 -11.93,0.47 -11.64,-2.13 -11.28,-4.10 -10.73,-5.67 -9.84,-7.07 -8.50,-8.53">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="0.52" y="-16.11" incLanes="ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="5.45,-14.72 5.83,-18.45 4.44,-18.88 4.08,-19.28 3.93,-19.80 4.01,-20.44 4.33,-21.26 1.02,-23.03 -0.36,-20.05 -0.95,-19.02 -1.68,-18.14 -2.75,-17.29 -4.31,-16.34 -2.50,-13.06 0.24,-14.45 1.29,-14.78 2.38,-14.91 3.71,-14.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="11.20" y="-15.50" incLanes="e25r_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="17.13,-9.39 19.09,-12.74 17.31,-14.30 15.94,-15.42 14.82,-16.36 13.81,-17.39 12.76,-18.76 11.54,-20.69 7.57,-20.31 8.00,-19.14 7.89,-18.75 7.58,-18.50 7.05,-18.39 6.31,-18.40 5.93,-14.67 8.62,-14.39 10.67,-14.07 12.32,-13.55 13.79,-12.70 15.32,-11.36">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="23.19" y="-1.70" incLanes="ring6_7_0" intLanes=":ring7_0_0 :ring7_1_0" shape="21.66,3.12 25.40,3.32 25.78,1.82 26.19,1.40 26.73,1.20 27.41,1.23 28.23,1.48 28.51,-2.21 26.28,-3.37 24.91,-4.53 24.00,-5.81 23.23,-7.26 22.24,-8.96 20.71,-10.99 17.01,-9.54 18.91,-7.30 20.26,-5.49 21.12,-3.82 21.59,-2.02 21.74,0.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e0r" to="ring2_3" fromLane="0" toLane="0" speed="4.77" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e10r" to="e4r" fromLane="0" toLane="0" speed="6.18" shape="-29.40,-0.94 -28.90,-0.93 -28.40,-0.92 -27.90,-0.91 -27.41,-0.91 -26.91,-0.91 -26.41,-0.92 -25.91,-0.94 -25.42,-0.96 -24.92,-0.99 -24.43,-1.02 -23.93,-1.07 -23.44,-1.13 -22.95,-1.20 -22.47,-1.30 -21.99,-1.40 -21.50,-1.52 -21.03,-1.66 -20.55,-1.80 -20.08,-1.96" via=":j9_1_0" dir="s" state="M"/>
    <connection from="e11" to="e24" fromLane="0" toLane="0" speed="6.45" shape="2.84,-22.48 3.02,-22.93 3.18,-23.38 3.34,-23.84 3.49,-24.29 3.63,-24.75 3.75,-25.21 3.87,-25.67 3.97,-26.13 4.06,-26.60 4.14,-27.07 4.21,-27.54 4.28,-28.01 4.33,-28.48 4.38,-28.96 4.43,-29.44 4.47,-29.93 4.50,-30.41" via=":j8_1_0" dir="s" state="M"/>
    <connection from="e12" to="e0r" fromLane="0" toLane="0" speed="6.54" shape="-3.25,36.60 -3.12,36.13 -2.99,35.66 -2.87,35.19 -2.75,34.72 -2.64,34.26 -2.53,33.79 -2.43,33.32 -2.34,32.85 -2.25,32.39 -2.17,31.92 -2.11,31.44 -2.05,30.97 -2.00,30.50 -1.97,30.02 -1.94,29.55 -1.94,29.07 -1.94,28.59 -1.95,28.11 -1.98,27.63 -2.01,27.15 -2.06,26.67" via=":j7_1_0" dir="s" state="M"/>
    <connection from="e17r" to="e25r" fromLane="0" toLane="0" speed="5.11" shape="8.00,-30.19 7.95,-29.69 7.91,-29.20 7.87,-28.70 7.83,-28.20 7.80,-27.71 7.79,-27.21 7.78,-26.72 7.79,-26.23 7.81,-25.74 7.85,-25.25 7.91,-24.76 8.00,-24.28 8.10,-23.81 8.22,-23.34 8.36,-22.87 8.52,-22.41 8.70,-21.95" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e20" to="e20_to_e5r_0" fromLane="0" toLane="0" speed="6.95" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e20_to_e5r_0" to="e5r_0" fromLane="0" toLane="0" speed="4.49" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e20r" to="e8r" fromLane="0" toLane="0" speed="7.26" via=":j4_1_0" dir="s" state="M"/>
    <connection from="e23" to="e12r" fromLane="0" toLane="0" speed="8.25" shape="3.66,26.87 3.45,27.31 3.24,27.76 3.03,28.20 2.83,28.65 2.64,29.10 2.45,29.55 2.26,30.00 2.08,30.45 1.91,30.91 1.74,31.36 1.57,31.82 1.41,32.28 1.25,32.74 1.10,33.21 0.95,33.67 0.81,34.14 0.67,34.60 0.53,35.07 0.40,35.54 0.26,36.01 0.13,36.49 0.01,36.96 -0.12,37.44" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e25r" to="ring6_7" fromLane="0" toLane="0" speed="8.23" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e26" to="e6" fromLane="0" toLane="0" speed="10.85" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e4r" to="ring4_5" fromLane="0" toLane="0" speed="8.13" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e5r_0" to="ring0_1" fromLane="0" toLane="0" speed="5.50" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e6" to="e8" fromLane="0" toLane="0" speed="11.82" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e6r" to="e26r" fromLane="0" toLane="0" via=":j1_1_0" dir="s" state="M"/>
    <connection from="e8" to="e20" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e8r" to="e6r" fromLane="0" toLane="0" via=":j3_1_0" dir="s" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" speed="8.76" shape="-21.57,3.33 -22.04,3.21 -22.50,3.10 -22.97,2.99 -23.43,2.88 -23.89,2.79 -24.36,2.69 -24.82,2.61 -25.29,2.54 -25.76,2.48 -26.23,2.42 -26.71,2.37 -27.18,2.32 -27.66,2.28 -28.14,2.23 -28.62,2.20 -29.10,2.16 -29.58,2.13" via=":j9_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e23" fromLane="0" toLane="0" speed="4.48" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="6.08" shape="10.88,19.87 10.42,20.02 9.96,20.16 9.49,20.29 9.02,20.41 8.55,20.51 8.08,20.60 7.60,20.68 7.12,20.75 6.64,20.81 6.16,20.85 5.67,20.88 5.19,20.90 4.70,20.90 4.22,20.89 3.74,20.87 3.25,20.84 2.77,20.80 2.29,20.74 1.81,20.67" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="6.94" shape="1.67,20.63 1.20,20.54 0.74,20.44 0.28,20.33 -0.18,20.21 -0.64,20.08 -1.09,19.93 -1.54,19.78 -1.99,19.61 -2.43,19.43 -2.86,19.24 -3.29,19.04 -3.72,18.83 -4.14,18.61 -4.55,18.37 -4.96,18.13 -5.36,17.87 -5.76,17.61 -6.14,17.34 -6.53,17.05 -6.90,16.76" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e9" fromLane="0" toLane="0" speed="4.67" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="7.25" shape="-12.41,9.43 -12.59,8.99 -12.76,8.54 -12.92,8.08 -13.07,7.62 -13.20,7.16 -13.33,6.70 -13.44,6.23 -13.54,5.76 -13.62,5.29 -13.70,4.81 -13.76,4.34 -13.81,3.86 -13.85,3.38 -13.88,2.90 -13.89,2.42 -13.89,1.94 -13.88,1.46 -13.86,0.98 -13.82,0.50" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="6.98" shape="-13.79,0.19 -13.73,-0.31 -13.66,-0.80 -13.58,-1.29 -13.48,-1.78 -13.37,-2.27 -13.25,-2.75 -13.11,-3.23 -12.96,-3.71 -12.80,-4.18 -12.63,-4.65 -12.44,-5.11 -12.24,-5.57 -12.03,-6.02 -11.81,-6.47 -11.58,-6.91 -11.33,-7.34 -11.07,-7.77 -10.80,-8.19 -10.52,-8.60 -10.23,-9.01 -9.93,-9.41 -9.62,-9.80 -9.30,-10.18 -8.96,-10.55 -8.62,-10.92 -8.27,-11.27" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="e11" fromLane="0" toLane="0" speed="4.60" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" speed="6.74" shape="-3.41,-14.70 -2.97,-14.91 -2.52,-15.11 -2.06,-15.30 -1.60,-15.47 -1.14,-15.63 -0.67,-15.78 -0.20,-15.92 0.28,-16.05 0.76,-16.16 1.24,-16.26 1.72,-16.35 2.21,-16.42 2.70,-16.49 3.18,-16.54 3.67,-16.57 4.17,-16.60 4.66,-16.61 5.15,-16.60 5.64,-16.59" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" speed="6.95" shape="6.19,-16.53 6.68,-16.49 7.18,-16.43 7.67,-16.37 8.16,-16.29 8.65,-16.19 9.13,-16.08 9.61,-15.97 10.09,-15.83 10.56,-15.69 11.04,-15.53 11.50,-15.36 11.96,-15.18 12.42,-14.99 12.87,-14.78 13.32,-14.56 13.76,-14.33 14.19,-14.09 14.62,-13.84 15.04,-13.57 15.45,-13.30 15.86,-13.01 16.25,-12.72 16.64,-12.41 17.03,-12.09 17.40,-11.76 17.76,-11.43 18.12,-11.08" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_7" to="e20r" fromLane="0" toLane="0" speed="5.94" via=":ring7_0_0" dir="r" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" speed="6.25" shape="18.86,-10.26 19.18,-9.90 19.48,-9.52 19.78,-9.14 20.07,-8.76 20.35,-8.36 20.61,-7.96 20.87,-7.55 21.12,-7.14 21.35,-6.71 21.58,-6.29 21.79,-5.85 21.99,-5.41 22.18,-4.97 22.36,-4.52 22.53,-4.07 22.69,-3.61 22.83,-3.15 22.97,-2.69 23.09,-2.22 23.19,-1.75 23.29,-1.27 23.38,-0.80 23.45,-0.32 23.51,0.16 23.55,0.64 23.59,1.13 23.61,1.61" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" speed="7.34" shape="23.60,1.81 23.60,2.29 23.59,2.77 23.57,3.25 23.53,3.73 23.48,4.21 23.42,4.68 23.35,5.16 23.26,5.63 23.17,6.10 23.06,6.57 22.94,7.03 22.80,7.50 22.66,7.95 22.50,8.41 22.33,8.86 22.16,9.30 21.96,9.74 21.76,10.18 21.55,10.61 21.33,11.03 21.09,11.45 20.85,11.86 20.59,12.27 20.33,12.67 20.05,13.06" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j1_0" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_1" to="e26r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e20_to_e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_0" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_1" to="e6r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_1" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_1" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e25r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_1" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_1" to="e4r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="e11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring7_0" to="e20r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring7_1" to="ring7_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0"/>

</net>
