<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:23.556268+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb1/rdb1.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb1/rdb1.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb1/rdb1.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb1.net.xml.lnop4w9_.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-24.96,-36.90,87.29,52.75" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.41954588876131 +lon_0=10.7543243132664 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.96" width="6.53" shape="10.68,-24.30 10.81,-21.34"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.33" width="6.04" shape="9.64,-28.84 9.75,-28.53"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.11" shape="-3.42,20.05,0.16 -4.87,22.67,0.16"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.94" width="4.31" shape="27.56,3.32,0.18 24.63,3.23"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.37" width="4.61" shape="-10.86,-12.12 -12.51,-14.91 -14.21,-17.13 -16.18,-19.55 -18.67,-22.95"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.40" width="4.33" shape="-2.96,19.39 -3.02,19.47,0.05 -3.09,19.51,0.08 -3.15,19.56,0.11 -3.21,19.64,0.16"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.30" shape="23.53,-4.45 26.45,-3.77,0.15"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.08" shape="30.40,-2.94,0.15 33.30,-2.17,0.15"/>
    </edge>
    <edge id=":j18_0" function="internal">
        <lane id=":j18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.79" width="4.99" shape="-7.38,26.92 -7.90,27.64 -9.66,29.97 -9.93,30.34 -10.20,30.72 -10.45,31.10 -10.70,31.48 -10.94,31.86 -11.18,32.25 -11.41,32.65 -11.63,33.05 -11.84,33.45 -12.05,33.85 -12.25,34.26 -12.44,34.67 -12.63,35.08 -12.81,35.49 -12.99,35.92 -13.11,36.21 -13.38,36.89 -14.16,38.83"/>
    </edge>
    <edge id=":j18_1" function="internal">
        <lane id=":j18_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.28" width="3.67" shape="-18.09,37.23 -17.30,35.29 -16.64,33.66 -16.51,33.34 -16.26,32.72 -15.70,31.33 -14.45,28.25 -13.88,26.86 -13.49,25.93 -12.91,24.55 -13.14,25.09"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.44" width="4.01" shape="60.27,14.41 56.50,12.90 50.10,10.33 49.20,9.97 48.28,9.59 46.90,9.01 45.98,8.62 45.07,8.23 44.29,7.91 43.69,7.65 42.43,7.11 41.99,6.93 41.55,6.75 41.10,6.58 40.66,6.41 40.21,6.24 39.76,6.08 39.30,5.93 38.85,5.78 38.39,5.64 37.93,5.50 37.47,5.37 37.01,5.25 36.54,5.13 36.08,5.02 35.63,4.92"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.32" length="3.42" width="8.41" shape="60.27,14.41 59.62,14.10 58.86,13.61 58.13,12.92 57.67,12.28"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.32" length="12.70" width="8.41" shape="57.67,12.28 57.54,12.10 57.09,11.16 56.83,10.14 56.76,9.06 56.90,8.06 57.03,6.81 57.10,6.50 57.24,5.85 57.46,5.13 57.73,4.43 58.07,3.75 58.46,3.10 58.91,2.48 59.42,1.90 59.98,1.37 60.55,0.93"/>
    </edge>
    <edge id=":j21_2" function="internal">
        <lane id=":j21_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.64" width="8.41" shape="36.82,-1.06 37.42,-0.94 37.91,-0.76 38.41,-0.57 38.90,-0.38 39.40,-0.17 39.89,0.04 40.38,0.26 40.87,0.49 41.35,0.72 41.83,0.96 42.30,1.21 42.78,1.46 43.21,1.68 43.64,1.90 44.07,2.12 44.50,2.33 44.94,2.54 45.37,2.74 45.81,2.94 46.25,3.14 46.68,3.34 47.12,3.54 47.56,3.73 48.15,3.98 48.32,4.63 47.85,7.05 48.33,7.22 48.81,7.38 49.31,7.52 49.80,7.63 50.30,7.74 50.80,7.82 51.31,7.88 51.82,7.93 52.33,7.95 52.84,7.96 53.35,7.95 53.86,7.92 54.36,7.87 54.87,7.81 55.37,7.72 55.87,7.62 56.36,7.50 56.64,7.42 57.94,7.05 58.42,6.90 58.90,6.74 59.38,6.56 59.85,6.37 60.32,6.17 60.78,5.96 61.23,5.73 61.68,5.49 62.12,5.23 62.55,4.97 62.97,4.69 63.13,4.58"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.56" width="5.50" shape="36.82,-1.06 37.42,-0.94 37.91,-0.76 38.41,-0.57 38.90,-0.38 39.40,-0.17 39.89,0.04 40.38,0.26 40.87,0.49 41.35,0.72 41.83,0.96 42.30,1.21 42.78,1.46 43.21,1.68 43.64,1.90 44.07,2.12 44.50,2.33 44.94,2.54 45.37,2.74 45.81,2.94 46.24,3.14 46.68,3.34 47.12,3.54 47.56,3.73 48.01,3.92 48.15,3.99 48.44,4.11 48.89,4.30 49.33,4.48 49.77,4.66 50.22,4.84 50.66,5.02 51.11,5.20 51.50,5.36 52.01,5.56 58.42,8.12 62.18,9.64"/>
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
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.56" width="4.30" shape="-10.11,-23.16 -9.22,-22.14 -8.58,-21.48 -7.89,-20.86 -6.85,-19.99"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.23" width="3.82" shape="-10.18,18.24,0.15 -10.11,18.09"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.42" width="3.82" shape="-13.06,24.90,0.15 -12.17,22.65,0.15"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.61" width="4.00" shape="20.90,3.75 18.20,4.63 16.40,5.42 14.77,6.51 12.56,8.30"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="10.29" width="4.00" shape="16.79,-0.74 16.45,1.97 15.62,4.39 14.33,6.50 12.56,8.30"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.05" width="4.57" shape="7.54,11.25 4.75,12.28 2.88,13.15 1.23,14.36 -0.89,16.42"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="11.16" width="4.00" shape="7.54,11.25 4.70,12.00 1.96,12.08 -0.66,11.50 -3.16,10.25"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="9.32" width="4.00" shape="-3.33,10.14 -5.62,8.62 -7.06,7.35 -8.11,5.75 -9.21,3.25"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.54" width="4.00" shape="-8.49,11.62 -8.27,9.09 -8.16,7.33 -8.40,5.61 -9.21,3.25"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.81" width="4.62" shape="-9.97,-3.39 -9.63,-5.99 -9.47,-7.84 -9.76,-9.59 -10.77,-11.94"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="10.38" width="4.00" shape="-9.97,-3.39 -9.42,-6.30 -8.43,-8.73 -7.00,-10.69 -5.14,-12.16"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.32" width="4.00" shape="-4.68,-18.28 -2.44,-16.70 -0.74,-15.84 1.13,-15.38 3.86,-15.04"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="9.55" width="4.00" shape="-4.96,-12.27 -2.55,-13.77 -0.78,-14.74 1.10,-15.16 3.86,-15.04"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.55" width="4.00" shape="10.77,-18.67 10.97,-15.87 11.41,-13.96 12.32,-12.21 13.93,-9.91"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="11.44" width="4.00" shape="4.06,-15.02 7.20,-14.41 9.89,-13.35 12.14,-11.85 13.93,-9.91"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.00" width="4.39" shape="14.05,-9.75 15.72,-7.74 17.18,-6.65 18.93,-5.94 21.45,-5.03"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="9.53" width="4.00" shape="14.05,-9.75 15.65,-7.44 16.51,-5.67 16.83,-3.74 16.80,-0.94"/>
    </edge>

    <edge id="e0" from="j6" to="j18" priority="1" shape="-22.55,52.75,0.15 -16.47,37.89,0.15">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="3.50" shape="-24.17,52.09,0.15 -18.09,37.23,0.15"/>
    </edge>
    <edge id="e0r" from="j18" to="j6" priority="1" shape="-16.47,37.89,0.15 -22.55,52.75,0.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.06" width="4.99" shape="-14.16,38.83,0.15 -20.24,53.69,0.15"/>
    </edge>
    <edge id="e10r" from="j7" to="ring4" priority="1" spreadType="center" shape="-6.85,-19.99 -5.70,-19.03 -4.67,-18.27 -3.90,-17.78 -2.34,-16.84 -2.00,-16.65 -1.67,-16.48 -0.75,-14.42">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.76" width="4.30" shape="-6.85,-19.99 -5.70,-19.03 -4.68,-18.28"/>
    </edge>
    <edge id="e12r" from="j8" to="ring2" priority="1" spreadType="center" shape="-10.11,18.09 -10.03,17.93 -9.84,17.50 -9.65,17.07 -9.50,16.67 -9.34,16.22 -9.18,15.79 -9.05,15.36 -9.07,15.14 -8.95,14.68 -8.85,14.24 -8.75,13.79 -8.67,13.35 -8.61,12.90 -8.55,12.45 -8.52,12.00 -8.49,11.55 -8.49,11.09 -8.50,10.64 -8.52,10.19 -8.57,9.74 -8.62,9.36 -8.77,8.36 -7.57,6.36">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.73" width="3.82" shape="-10.11,18.09 -10.03,17.93 -9.84,17.50 -9.65,17.07 -9.50,16.67 -9.34,16.22 -9.18,15.79 -9.05,15.36 -9.07,15.14 -8.95,14.68 -8.85,14.24 -8.75,13.79 -8.67,13.35 -8.61,12.90 -8.55,12.45 -8.52,12.00 -8.49,11.62"/>
    </edge>
    <edge id="e13r" from="ring6" to="j15" priority="1" spreadType="center" shape="15.85,-6.70 17.92,-7.14 18.25,-6.87 18.59,-6.61 18.94,-6.36 19.29,-6.12 19.66,-5.90 20.03,-5.68 20.42,-5.48 20.81,-5.29 21.21,-5.12 21.62,-4.96 22.03,-4.83 22.45,-4.70 24.06,-4.32 24.27,-4.28">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.16" width="4.39" shape="21.45,-5.03 21.62,-4.96 22.03,-4.83 22.45,-4.70 23.53,-4.45"/>
    </edge>
    <edge id="e15r" from="j21" to="j3" priority="1" shape="36.02,2.95,0.18 35.57,2.86,0.18">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="4.01" shape="35.63,4.92,0.18 35.31,4.85,0.18"/>
    </edge>
    <edge id="e16r" from="j19" to="j7" priority="1" spreadType="center" shape="-22.01,-36.90 -10.11,-23.16">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.18" width="4.27" customShape="1" shape="-22.01,-36.90 -10.11,-23.16"/>
    </edge>
    <edge id="e17" from="j9" to="j8" priority="1" shape="-11.01,24.78,0.15 -10.36,23.27,0.15 -9.95,22.36,0.15 -9.69,21.77,0.15 -9.28,20.86,0.15 -8.87,19.95,0.15 -8.45,19.05,0.15">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.84" width="3.82" shape="-12.17,22.65,0.15 -12.11,22.50,0.15 -11.69,21.58,0.15 -11.43,20.99,0.15 -11.02,20.08,0.15 -10.61,19.15,0.15 -10.18,18.24,0.15"/>
    </edge>
    <edge id="e19r" from="j0" to="ring5" priority="1" spreadType="center" shape="10.84,-22.03 10.83,-21.85 10.81,-21.39 10.79,-20.78 10.76,-19.68 10.76,-19.23 10.77,-18.78 10.79,-18.34 10.82,-17.89 10.86,-17.44 10.90,-17.00 10.96,-16.56 11.02,-16.12 11.09,-15.68 11.17,-15.24 10.28,-13.15">
        <lane id="e19r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.67" width="6.53" shape="10.81,-21.34 10.79,-20.78 10.76,-19.68 10.76,-19.23 10.77,-18.78 10.77,-18.67"/>
    </edge>
    <edge id="e22r" from="j18" to="j9" priority="1" shape="-11.22,25.27,0.15 -11.01,24.78,0.15">
        <lane id="e22r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.67" shape="-13.14,25.09,0.15 -13.06,24.90,0.15"/>
    </edge>
    <edge id="e25" from="j11" to="ring0" priority="1" spreadType="center" shape="25.39,3.27 24.88,3.24 24.42,3.23 23.98,3.23 23.55,3.25 23.38,3.27 22.92,3.32 22.48,3.39 22.04,3.47 21.60,3.57 21.17,3.67 20.75,3.80 20.32,3.93 19.91,4.08 19.49,4.24 19.09,4.42 18.69,4.61 18.30,4.81 17.90,5.03 17.62,5.19 15.41,4.54">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.78" width="4.31" shape="24.63,3.23 24.42,3.23 23.98,3.23 23.55,3.25 23.38,3.27 22.92,3.32 22.48,3.39 22.04,3.47 21.60,3.57 21.17,3.67 20.90,3.75"/>
    </edge>
    <edge id="e27r" from="j14" to="j10" priority="1" shape="-5.01,18.39,0.16 -5.23,18.84,0.16 -6.01,20.37,0.16">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.45" width="4.33" shape="-3.21,19.64,0.16 -3.30,19.82,0.16 -3.42,20.05,0.16"/>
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
    <edge id="e32" from="ring3" to="j12" priority="1" spreadType="center" shape="-8.41,-8.16 -10.01,-9.42 -10.11,-9.84 -10.22,-10.26 -10.35,-10.67 -10.48,-11.08 -10.63,-11.49 -10.79,-11.89 -10.97,-12.29 -11.15,-12.68 -11.35,-13.07 -11.56,-13.45 -11.79,-13.82 -12.02,-14.19 -12.27,-14.56 -12.05,-14.62 -12.18,-14.78">
        <lane id="e32_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="4.62" shape="-10.77,-11.94 -10.86,-12.12"/>
    </edge>
    <edge id="e33r" from="j16" to="j21" priority="1" shape="31.41,-0.52,0.15 32.99,-0.15,0.15 33.47,-0.01,0.15 33.95,0.13,0.15 34.43,0.27,0.15 34.90,0.43,0.15 35.38,0.59,0.15 35.85,0.76,0.15 36.31,0.93,0.15 36.61,1.05,0.15">
        <lane id="e33r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.70" width="4.08" shape="33.30,-2.17,0.15 33.48,-2.13,0.15 34.04,-1.97,0.15 34.52,-1.83,0.15 35.04,-1.68,0.15 35.55,-1.50,0.15 36.05,-1.34,0.15 36.55,-1.16,0.15 36.82,-1.06,0.15"/>
    </edge>
    <edge id="e35" from="j12" to="j20" priority="1" spreadType="center" shape="-14.39,-18.80 -14.73,-19.34 -24.96,-34.28">
        <lane id="e35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.87" width="4.61" customShape="1" shape="-18.67,-22.95 -25.95,-33.60"/>
        <lane id="e35_1" index="1" allow="emergency authority" speed="13.89" length="12.87" width="0.22" customShape="1" shape="-16.72,-24.37 -23.97,-34.95"/>
    </edge>
    <edge id="e36" from="j13" to="j21" priority="1" shape="81.78,20.46,0.15 61.16,12.19,0.15">
        <lane id="e36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="4.78" shape="80.89,22.68,0.15 60.27,14.41,0.15"/>
    </edge>
    <edge id="e36r" from="j21" to="j13" priority="1" shape="61.16,12.19,0.15 81.78,20.46,0.15">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.22" width="5.50" shape="62.18,9.64,0.15 82.80,17.91,0.15"/>
    </edge>
    <edge id="e38r" from="ring1" to="j14" priority="1" spreadType="center" shape="2.64,11.92 2.16,14.09 1.80,14.30 1.45,14.53 1.09,14.76 0.75,15.00 0.41,15.26 0.08,15.53 -0.25,15.81 -0.56,16.10 -0.87,16.40 -1.17,16.71 -1.46,17.03 -1.74,17.37 -2.01,17.71 -2.27,18.01 -2.34,18.15">
        <lane id="e38r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.64" width="4.57" shape="-0.89,16.42 -1.17,16.71 -1.46,17.03 -1.74,17.37 -2.01,17.71 -2.27,18.01 -2.96,19.39"/>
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
    <edge id="e9r" from="j21" to="j5" priority="1" shape="62.98,4.36,0.15 63.39,4.07,0.15 63.79,3.77,0.15 64.18,3.45,0.15 64.56,3.13,0.15 64.93,2.79,0.15 65.29,2.45,0.15 65.65,2.09,0.15 65.99,1.73,0.15 66.32,1.35,0.15 66.64,0.97,0.15 66.95,0.58,0.15 67.24,0.17,0.15 68.38,-1.52,0.15">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.96" width="8.41" shape="60.55,0.93,0.15 60.91,0.67,0.15 61.19,0.46,0.15 61.49,0.22,0.15 61.78,-0.03,0.15 62.06,-0.29,0.15 62.36,-0.56,0.15 62.64,-0.84,0.15 62.87,-1.09,0.15 63.12,-1.38,0.15 63.39,-1.69,0.15 63.59,-1.94,0.15 63.76,-2.20,0.15 64.02,-2.58,0.15"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="15.41,4.54 14.24,6.44 12.78,8.12 11.07,9.53 9.14,10.65 7.05,11.43 4.87,11.86 2.64,11.92">
        <lane id="ring0_1_0" index="0" speed="8.33" length="5.87" width="4.00" shape="12.56,8.30 11.07,9.53 9.14,10.65 7.54,11.25"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="2.64,11.92 0.66,11.67 -1.27,11.12 -3.09,10.30 -4.78,9.21 -6.28,7.89 -7.57,6.36">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-3.16,10.25 -3.33,10.14"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-7.57,6.36 -8.71,4.49 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.90,-4.05 -9.33,-6.16 -8.41,-8.16">
        <lane id="ring2_3_0" index="0" speed="8.33" length="6.77" width="4.00" shape="-9.21,3.25 -9.53,2.46 -10.00,0.32 -10.13,-1.87 -9.97,-3.39"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-8.41,-8.16 -7.29,-9.84 -5.93,-11.34 -4.37,-12.62 -2.62,-13.66 -0.75,-14.42">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-5.14,-12.16 -4.96,-12.27"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-0.75,-14.42 1.48,-14.92 3.76,-15.05 6.03,-14.79 8.22,-14.15 10.28,-13.15">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.20" width="4.00" shape="3.86,-15.04 4.06,-15.02"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="10.28,-13.15 12.04,-11.90 13.59,-10.38 14.86,-8.63 15.85,-6.70">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="4.00" shape="13.93,-9.91 14.05,-9.75"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="15.85,-6.70 16.54,-4.49 16.85,-2.19 16.76,0.12 16.27,2.39 15.41,4.54">
        <lane id="ring6_0_0" index="0" speed="8.33" length="0.20" width="4.00" shape="16.80,-0.94 16.79,-0.74"/>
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
    <junction id="j12" type="priority" x="-12.86" y="-19.14" z="0.01" incLanes="e32_0" intLanes=":j12_0_0" shape="-13.98,-12.97,0.01 -5.75,-8.78,0.01 -16.63,-24.44,0.01 -20.53,-21.58,0.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="dead_end" x="81.78" y="20.46" z="0.15" incLanes="e36r_0" intLanes="" shape="81.78,20.46,0.15 83.83,15.36,0.15 81.78,20.46,0.15"/>
    <junction id="j14" type="priority" x="-5.01" y="18.39" z="0.16" incLanes="e38r_0" intLanes=":j14_0_0" shape="-1.47,20.86,0.16 -5.09,18.34,0.16 -1.12,20.29,0.16">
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
    <junction id="j19" type="dead_end" x="-22.01" y="-36.90" z="0.01" incLanes="" intLanes="" shape="-23.62,-35.50,0.01 -20.40,-38.30,0.01"/>
    <junction id="j2" type="dead_end" x="87.29" y="-32.68" z="0.15" incLanes="e7r_0" intLanes="" shape="80.94,-39.68,0.15 87.29,-32.68,0.15"/>
    <junction id="j20" type="dead_end" x="-24.96" y="-34.28" incLanes="e35_0 e35_1" intLanes="" shape="-27.86,-32.30 -23.88,-35.02"/>
    <junction id="j21" type="priority" x="49.50" y="6.62" z="0.16" incLanes="e36_0 e33r_0" intLanes=":j21_0_0 :j21_4_0 :j21_2_0 :j21_3_0" shape="59.38,16.63,0.16 63.21,7.09,0.16 62.02,6.32,0.16 61.85,5.88,0.16 61.95,5.41,0.16 62.32,4.90,0.16 62.98,4.36,0.16 58.13,-2.51,0.16 55.73,-1.24,0.16 52.90,-0.52,0.16 49.63,-0.35,0.16 45.93,-0.71,0.16 41.79,-1.62,0.16 37.23,-3.08,0.16 35.23,6.88,0.16 40.62,8.15,0.16 44.48,9.47,0.16 47.56,10.89,0.16 50.59,12.51,0.16 54.28,14.40,0.16">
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
    <junction id="j7" type="priority" x="-10.52" y="-20.48" incLanes="e16r_0" intLanes=":j7_0_0" shape="-8.23,-18.34 -5.47,-21.64 -6.67,-22.64 -7.07,-23.01 -7.46,-23.40 -7.91,-23.88 -8.50,-24.56 -11.72,-21.76 -10.52,-20.40 -10.08,-19.94 -9.61,-19.51 -9.03,-19.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-8.44" y="19.03" z="0.15" incLanes="e17_0" intLanes=":j8_0_0" shape="-8.37,18.89,0.15 -11.79,17.18,0.15 -11.93,17.47,0.15 -8.47,19.09,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-11.01" y="24.78" z="0.15" incLanes="e22r_0" intLanes=":j9_0_0" shape="-10.42,23.40,0.15 -13.93,21.91,0.15 -14.98,24.72,0.15 -11.60,26.16,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="15.41" y="4.54" incLanes="e25_0 ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="20.58,6.13 21.21,1.45 19.78,1.48 19.32,1.23 19.00,0.79 18.83,0.18 18.79,-0.60 14.84,-2.13 14.71,1.30 14.19,2.89 13.36,4.40 12.22,5.83 10.78,7.18 14.32,9.40 16.26,7.62 17.11,7.20 18.05,6.90 19.19,6.59">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="2.64" y="11.92" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="7.62,13.35 7.47,9.14 3.85,9.91 2.08,9.86 0.33,9.51 -1.39,8.86 -3.09,7.92 -3.73,12.20 -2.54,13.07 -2.31,13.59 -2.33,14.15 -2.60,14.77 -3.11,15.45 1.38,17.42 3.48,15.59 4.25,14.98 5.07,14.46 6.13,13.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-7.57" y="6.36" incLanes="ring1_2_0 e12r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-4.65,11.68 -1.42,8.86 -4.44,7.24 -5.36,6.40 -6.07,5.37 -6.73,4.01 -7.48,2.20 -10.94,4.30 -10.32,6.51 -10.29,7.32 -10.35,8.16 -10.42,9.17 -10.42,10.51 -6.66,12.68 -6.31,11.61 -6.01,11.36 -5.64,11.29 -5.18,11.39">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-8.41" y="-8.16" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-2.44,-11.44 -5.97,-13.89 -7.30,-13.21 -7.91,-13.22 -8.50,-13.45 -9.05,-13.92 -9.56,-14.61 -13.03,-11.24 -12.02,-8.84 -11.78,-7.91 -11.70,-6.95 -11.74,-5.79 -11.89,-4.25 -8.05,-2.53 -7.15,-6.17 -6.33,-7.73 -5.28,-9.13 -3.98,-10.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-0.75" y="-14.42" incLanes="e10r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="4.69,-12.93 3.81,-17.06 1.21,-17.48 0.32,-17.78 -0.52,-18.20 -1.49,-18.79 -2.70,-19.57 -6.61,-17.03 -5.56,-15.86 -5.42,-15.26 -5.54,-14.65 -5.92,-14.03 -6.56,-13.41 -4.90,-9.50 -2.18,-11.70 -0.64,-12.41 1.01,-12.85 2.79,-13.02">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="10.28" y="-13.15" incLanes="e19r_0 ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="13.37,-7.16 15.90,-10.61 14.55,-12.96 14.32,-13.91 14.24,-14.92 14.21,-16.14 14.11,-17.72 7.50,-19.60 7.17,-17.99 6.75,-17.46 6.18,-17.12 5.44,-16.95 4.53,-16.97 2.73,-12.99 5.09,-12.94 7.21,-12.53 9.10,-11.74 10.76,-10.59 12.18,-9.06">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="15.85" y="-6.70" incLanes="ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="14.68,0.29 18.80,-0.91 19.13,-2.27 19.50,-2.66 19.99,-2.87 20.62,-2.90 21.42,-2.72 21.47,-7.41 18.86,-8.70 17.99,-9.20 17.19,-9.78 16.28,-10.57 15.12,-11.68 11.40,-9.73 12.74,-8.23 13.76,-6.66 14.46,-5.02 14.85,-3.32 14.92,-1.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":j21_4_0" type="internal" x="57.67" y="12.28" incLanes=":j21_1_0 e33r_0" intLanes=":j21_2_0 :j21_3_0"/>

    <connection from="e0" to="e22r" fromLane="0" toLane="0" shape="-18.09,37.23 -17.30,35.29 -16.64,33.66 -16.51,33.34 -16.26,32.72 -15.70,31.33 -14.45,28.25 -13.88,26.86 -13.49,25.93 -12.91,24.55 -13.14,25.09" via=":j18_1_0" dir="s" state="M"/>
    <connection from="e10r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e12r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e13r" to="e40r" fromLane="0" toLane="0" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e15r" to="e8r" fromLane="0" toLane="0" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e10r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e17" to="e12r" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e19r" to="ring5_6" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e22r" to="e17" fromLane="0" toLane="0" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e25" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e27r" to="e2r" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e29r" to="e25" fromLane="0" toLane="0" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e0r" fromLane="0" toLane="0" shape="-7.38,26.92 -7.90,27.64 -9.66,29.97 -9.93,30.34 -10.20,30.72 -10.45,31.10 -10.70,31.48 -10.94,31.86 -11.18,32.25 -11.41,32.65 -11.63,33.05 -11.84,33.45 -12.05,33.85 -12.25,34.26 -12.44,34.67 -12.63,35.08 -12.81,35.49 -12.99,35.92 -13.11,36.21 -13.38,36.89 -14.16,38.83" via=":j18_0_0" dir="s" state="M"/>
    <connection from="e30" to="e6r" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e32" to="e35" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e33r" to="e9r" fromLane="0" toLane="0" shape="36.82,-1.06 37.42,-0.94 37.91,-0.76 38.41,-0.57 38.90,-0.38 39.40,-0.17 39.89,0.04 40.38,0.26 40.87,0.49 41.35,0.72 41.83,0.96 42.30,1.21 42.78,1.46 43.21,1.68 43.64,1.90 44.07,2.12 44.50,2.33 44.94,2.54 45.37,2.74 45.81,2.94 46.25,3.14 46.68,3.34 47.12,3.54 47.56,3.73 48.15,3.98 48.32,4.63 47.85,7.05 48.33,7.22 48.81,7.38 49.31,7.52 49.80,7.63 50.30,7.74 50.80,7.82 51.31,7.88 51.82,7.93 52.33,7.95 52.84,7.96 53.35,7.95 53.86,7.92 54.36,7.87 54.87,7.81 55.37,7.72 55.87,7.62 56.36,7.50 56.64,7.42 57.94,7.05 58.42,6.90 58.90,6.74 59.38,6.56 59.85,6.37 60.32,6.17 60.78,5.96 61.23,5.73 61.68,5.49 62.12,5.23 62.55,4.97 62.97,4.69 63.14,4.58 60.55,0.93" via=":j21_2_0" dir="r" state="M"/>
    <connection from="e33r" to="e36r" fromLane="0" toLane="0" shape="36.82,-1.06 37.42,-0.94 37.91,-0.76 38.41,-0.57 38.90,-0.38 39.40,-0.17 39.89,0.04 40.38,0.26 40.87,0.49 41.35,0.72 41.83,0.96 42.30,1.21 42.78,1.46 43.21,1.68 43.64,1.90 44.07,2.12 44.50,2.33 44.94,2.54 45.37,2.74 45.81,2.94 46.24,3.14 46.68,3.34 47.12,3.54 47.56,3.73 48.01,3.92 48.15,3.99 48.44,4.11 48.89,4.30 49.33,4.48 49.77,4.66 50.22,4.84 50.66,5.02 51.11,5.20 51.50,5.36 52.01,5.56 58.42,8.12 62.18,9.64" via=":j21_3_0" dir="s" state="M"/>
    <connection from="e36" to="e15r" fromLane="0" toLane="0" shape="60.27,14.41 56.50,12.90 50.10,10.33 49.20,9.97 48.28,9.59 46.90,9.01 45.98,8.62 45.07,8.23 44.29,7.91 43.69,7.65 42.43,7.11 41.99,6.93 41.55,6.75 41.10,6.58 40.66,6.41 40.21,6.24 39.76,6.08 39.30,5.93 38.85,5.78 38.39,5.64 37.93,5.50 37.47,5.37 37.01,5.25 36.54,5.13 36.08,5.02 35.63,4.92" via=":j21_0_0" dir="s" state="M"/>
    <connection from="e36" to="e9r" fromLane="0" toLane="0" shape="60.27,14.41 59.62,14.10 58.86,13.61 58.13,12.92 57.54,12.10 57.09,11.16 56.83,10.14 56.76,9.06 56.90,8.06 57.03,6.81 57.10,6.50 57.24,5.85 57.46,5.13 57.73,4.43 58.07,3.75 58.46,3.10 58.91,2.48 59.42,1.90 59.98,1.37 60.55,0.93" via=":j21_1_0" dir="l" state="m"/>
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
    <connection from=":j21_0" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_1" to="e9r" fromLane="0" toLane="0" via=":j21_4_0" dir="l" state="m"/>
    <connection from=":j21_4" to="e9r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j21_2" to="e9r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j21_3" to="e36r" fromLane="0" toLane="0" dir="s" state="M"/>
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
