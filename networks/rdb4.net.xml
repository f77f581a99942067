<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:30.448878+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb4/rdb4.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb4/rdb4.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb4/rdb4.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb4.net.xml.iv3v_n_1.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-42.22,-74.67,76.68,73.55" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.42175972920298 +lon_0=10.83009199220038 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.12" width="3.87" shape="27.74,6.47 29.69,5.60"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.40" width="3.61" shape="7.82,-30.20 7.81,-28.65 7.78,-28.09 7.72,-27.20 7.70,-26.75 7.70,-26.30 7.71,-26.14 7.72,-25.88 7.75,-25.44 7.81,-25.00 7.88,-24.57 7.96,-24.14 8.07,-23.72 8.19,-23.30 8.32,-22.88 8.48,-22.45 8.70,-21.95"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.06" width="3.50" shape="2.88,-22.56 3.06,-23.00 3.22,-23.42 3.37,-23.84 3.51,-24.27 3.64,-24.71 3.76,-25.14 3.88,-25.58 3.98,-26.03 4.05,-26.35 4.07,-26.46 4.16,-26.92 4.23,-27.38 4.36,-28.32 4.40,-28.88 4.50,-30.41"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.63" width="3.30" shape="-22.02,3.06 -22.20,3.02 -22.68,2.91 -23.15,2.82 -23.63,2.72 -24.11,2.64 -24.59,2.56 -25.07,2.49 -25.46,2.44 -26.03,2.37 -26.52,2.32 -27.00,2.28 -27.49,2.25 -29.58,2.13"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.45" width="3.50" shape="-29.40,-0.94 -27.29,-1.05 -26.58,-0.99 -26.11,-0.97 -25.65,-0.95 -25.32,-0.95 -24.85,-0.97 -24.40,-0.99 -23.94,-1.03 -23.49,-1.09 -23.04,-1.16 -22.59,-1.24 -22.14,-1.33 -21.70,-1.44 -21.26,-1.56 -20.82,-1.70 -20.38,-1.84 -20.08,-1.96"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.46" shape="35.81,5.09 33.35,4.96"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.75" width="3.87" shape="28.61,6.07 27.93,6.38"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.01" width="3.16" shape="61.75,7.16,0.14 58.76,6.78,0.14"/>
    </edge>
    <edge id=":j2_1" function="internal">
        <lane id=":j2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="3.50" shape="59.00,3.46,0.14 61.98,3.67,0.14"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.01" width="3.42" shape="43.29,5.38,0.14 40.28,5.31,0.14"/>
    </edge>
    <edge id=":j4_1" function="internal">
        <lane id=":j4_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="3.50" shape="40.51,1.86,0.14 43.49,2.06,0.14"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.62" width="3.46" shape="37.63,5.17,0.14 36.01,5.10"/>
    </edge>
    <edge id=":j5_1" function="internal">
        <lane id=":j5_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.03" width="3.50" shape="34.82,1.51 35.71,1.64,0.04 36.32,1.68,0.07 36.94,1.69,0.10 37.83,1.72,0.14"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="3.15" shape="8.24,-34.14,0.06 7.88,-31.16,0.06"/>
    </edge>
    <edge id=":j7_1" function="internal">
        <lane id=":j7_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="3.50" shape="4.56,-31.36,0.06 4.75,-34.36,0.06"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.25" width="2.98" shape="3.66,26.87 3.33,27.57 3.13,28.01 2.93,28.46 2.73,28.91 2.54,29.37 2.35,29.82 2.16,30.28 1.98,30.73 1.80,31.19 1.63,31.65 1.46,32.12 1.29,32.58 1.13,33.05 0.98,33.51 0.83,33.99 0.69,34.46 0.55,34.93 0.42,35.41 -0.12,37.44"/>
    </edge>
    <edge id=":j9_1" function="internal">
        <lane id=":j9_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.08" width="3.96" shape="-3.25,36.60 -2.71,34.57 -2.61,34.19 -2.54,33.93 -2.43,33.47 -2.34,33.01 -2.25,32.56 -2.17,32.10 -2.11,31.64 -2.05,31.18 -2.01,30.71 -1.98,30.25 -1.95,29.79 -1.94,29.32 -1.94,28.86 -1.94,28.40 -1.96,27.93 -1.99,27.47 -2.02,27.01 -2.06,26.67"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.79" width="4.00" shape="27.82,6.53 25.33,8.03 23.62,9.11 22.15,10.43 20.34,12.67"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="10.20" width="4.00" shape="23.53,3.23 23.29,6.24 22.90,8.31 22.03,10.20 20.34,12.67"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.88" length="9.86" width="3.98" shape="11.14,19.77 8.46,20.87 6.73,21.95 5.42,23.52 4.04,26.05"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="9.77" width="4.00" shape="11.14,19.77 8.44,20.78 6.47,21.26 4.47,21.21 1.67,20.63"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="9.58" width="4.00" shape="1.47,20.58 -1.29,19.93 -3.19,19.36 -4.89,18.41 -7.05,16.62"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.66" width="4.00" shape="-2.35,24.73 -2.99,21.96 -3.74,20.13 -4.98,18.56 -7.05,16.62"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.17" length="9.61" width="4.10" shape="-12.11,10.11 -13.50,7.87 -15.13,6.08 -16.98,4.74 -19.06,3.85"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="10.06" width="4.00" shape="-12.11,10.11 -13.39,7.45 -13.98,5.47 -14.06,3.40 -13.81,0.44"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.53" width="4.00" shape="-18.03,-2.91 -15.53,-4.24 -13.80,-5.20 -12.31,-6.42 -10.53,-8.57"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="9.61" width="4.00" shape="-13.79,0.24 -13.49,-2.58 -13.04,-4.51 -12.16,-6.26 -10.53,-8.57"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.17" width="4.39" shape="-4.17,-14.28 -1.60,-15.79 -0.01,-17.14 1.16,-18.89 2.45,-21.59"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="10.56" width="4.00" shape="-4.17,-14.28 -1.45,-15.69 0.65,-16.42 2.85,-16.65 5.92,-16.55"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.63" width="4.00" shape="9.26,-20.87 10.67,-18.38 11.70,-16.67 13.00,-15.21 15.21,-13.46"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="9.84" width="4.00" shape="6.12,-16.54 9.01,-16.34 11.00,-15.95 12.82,-15.09 15.21,-13.46"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.91" length="9.47" width="3.50" shape="21.65,-6.12 23.03,-3.72 24.31,-2.25 25.99,-1.23 28.57,-0.19"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="8.33" length="9.57" width="4.00" shape="21.65,-6.12 22.92,-3.61 23.55,-1.75 23.71,0.21 23.55,3.03"/>
    </edge>

    <edge id="e0r" from="j9" to="ring2" priority="1" spreadType="center" shape="-2.06,26.67 -2.09,26.47 -2.23,25.41 -2.33,24.84 -2.42,24.39 -2.52,23.97 -2.64,23.55 -2.77,23.14 -2.91,22.73 -3.06,22.32 -3.23,21.93 -3.41,21.53 -3.60,21.15 -3.05,19.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.96" width="3.96" shape="-2.06,26.67 -2.09,26.47 -2.23,25.41 -2.33,24.84 -2.35,24.73"/>
    </edge>
    <edge id="e10" from="j11" to="j3" priority="1" shape="-29.48,0.48,0.12 -38.31,-0.04,0.12 -42.22,-0.27,0.12">
        <lane id="e10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.76" width="3.30" shape="-29.58,2.13,0.12 -38.41,1.61,0.12 -42.32,1.38,0.12"/>
    </edge>
    <edge id="e10r" from="j3" to="j11" priority="1" shape="-42.22,-0.27,0.12 -38.31,-0.04,0.12 -29.48,0.48,0.12">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.76" width="2.85" shape="-42.14,-1.69,0.12 -38.23,-1.46,0.12 -29.40,-0.94,0.12"/>
    </edge>
    <edge id="e11" from="ring5" to="j10" priority="1" spreadType="center" shape="0.52,-16.11 0.35,-18.34 0.62,-18.66 0.88,-18.99 1.13,-19.33 1.37,-19.68 1.60,-20.04 1.82,-20.40 2.02,-20.77 2.27,-21.24 2.47,-21.63 2.66,-22.05 2.74,-22.19 2.84,-22.48">
        <lane id="e11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.97" width="4.39" shape="2.45,-21.59 2.66,-22.05 2.74,-22.19 2.84,-22.48"/>
    </edge>
    <edge id="e12" from="j0" to="j9" priority="1" shape="-11.59,73.55,0.13 -10.31,69.16,0.13 -9.76,67.23,0.13 -9.35,65.79,0.13 -8.81,63.86,0.13 -8.54,62.90,0.13 -8.01,60.97,0.13 -3.74,45.18,0.13 -1.56,37.05,0.13">
        <lane id="e12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.82" width="3.50" shape="-13.27,73.06,0.13 -11.99,68.67,0.13 -11.44,66.75,0.13 -11.03,65.32,0.13 -10.50,63.39,0.13 -10.23,62.43,0.13 -9.70,60.51,0.13 -5.43,44.72,0.13 -3.25,36.60,0.13"/>
    </edge>
    <edge id="e12r" from="j9" to="j0" priority="1" shape="-1.56,37.05,0.13 -3.74,45.18,0.13 -8.01,60.97,0.13 -8.54,62.90,0.13 -8.81,63.86,0.13 -9.35,65.79,0.13 -9.76,67.23,0.13 -10.31,69.16,0.13 -11.59,73.55,0.13">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.89" width="2.98" shape="-0.12,37.44,0.13 -2.30,45.57,0.13 -6.57,61.36,0.13 -7.10,63.30,0.13 -7.38,64.26,0.13 -7.92,66.19,0.13 -8.33,67.64,0.13 -8.88,69.57,0.13 -10.16,73.97,0.13"/>
    </edge>
    <edge id="e17" from="j7" to="j6" priority="1" shape="6.40,-32.75,0.06 7.22,-45.90,0.06 7.34,-47.90,0.06 7.41,-48.90,0.06 7.52,-50.39,0.06 7.62,-51.89,0.06 7.70,-52.89,0.06 7.78,-53.88,0.06 7.90,-55.38,0.06 8.02,-56.87,0.06 8.15,-58.37,0.06 8.24,-59.36,0.06 8.43,-61.51,0.06 8.62,-63.51,0.06 8.77,-65.00,0.06 8.97,-66.99,0.06 9.13,-68.48,0.06 9.35,-70.47,0.06 9.51,-71.96,0.06 9.63,-72.95,0.06 9.83,-74.67,0.06">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.66" width="3.50" shape="4.75,-34.36,0.06 5.47,-46.01,0.06 5.59,-48.01,0.06 5.66,-49.03,0.06 5.77,-50.51,0.06 5.87,-52.02,0.06 5.96,-53.03,0.06 6.04,-54.02,0.06 6.16,-55.52,0.06 6.28,-57.02,0.06 6.41,-58.52,0.06 6.50,-59.52,0.06 6.69,-61.67,0.06 6.88,-63.68,0.06 7.03,-65.18,0.06 7.23,-67.17,0.06 7.39,-68.67,0.06 7.61,-70.66,0.06 7.77,-72.16,0.06 7.89,-73.16,0.06 8.09,-74.87,0.06"/>
    </edge>
    <edge id="e17r" from="j6" to="j7" priority="1" shape="9.83,-74.67,0.06 9.63,-72.95,0.06 9.51,-71.96,0.06 9.35,-70.47,0.06 9.13,-68.48,0.06 8.97,-66.99,0.06 8.77,-65.00,0.06 8.62,-63.51,0.06 8.43,-61.51,0.06 8.24,-59.36,0.06 8.15,-58.37,0.06 8.02,-56.87,0.06 7.90,-55.38,0.06 7.78,-53.88,0.06 7.70,-52.89,0.06 7.62,-51.89,0.06 7.52,-50.39,0.06 7.41,-48.90,0.06 7.34,-47.90,0.06 7.22,-45.90,0.06 6.40,-32.75,0.06">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.47" width="3.50" shape="11.57,-74.47,0.06 11.37,-72.74,0.06 11.25,-71.76,0.06 11.09,-70.28,0.06 10.87,-68.29,0.06 10.71,-66.81,0.06 10.51,-64.82,0.06 10.36,-63.34,0.06 10.17,-61.35,0.06 9.98,-59.20,0.06 9.89,-58.22,0.06 9.76,-56.72,0.06 9.64,-55.24,0.06 9.52,-53.74,0.06 9.44,-52.75,0.06 9.37,-51.76,0.06 9.27,-50.27,0.06 9.16,-48.77,0.06 9.09,-47.79,0.06 8.97,-45.79,0.06 8.24,-34.14,0.06"/>
    </edge>
    <edge id="e20" from="j5" to="j12" priority="1" spreadType="center" shape="35.58,5.08 35.18,5.06">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.46" shape="36.01,5.10 35.81,5.09"/>
    </edge>
    <edge id="e20_to_e5r_0" from="j12" to="j13" priority="1" spreadType="center" shape="36.20,5.31 35.82,5.30 35.28,5.09 35.03,5.06 34.00,4.99 33.88,4.98 33.42,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.70,5.60 29.27,5.77 27.24,6.69">
        <lane id="e20_to_e5r_0_0" index="0" speed="13.89" length="4.92" shape="33.35,4.96 33.03,4.96 32.58,4.98 32.15,5.02 31.73,5.08 31.32,5.15 30.90,5.23 30.50,5.34 30.09,5.46 29.70,5.60 29.27,5.77 28.61,6.07"/>
    </edge>
    <edge id="e20r" from="ring7" to="j5" priority="1" spreadType="center" shape="23.19,-1.70 25.44,-1.86 25.76,-1.62 26.09,-1.39 26.43,-1.18 26.78,-0.98 27.14,-0.79 27.52,-0.62 28.00,-0.41 28.44,-0.24 28.89,-0.07 29.12,0.02 29.32,0.10 29.77,0.25 30.22,0.41 30.68,0.55 31.13,0.69 31.59,0.82 32.05,0.94 32.51,1.05 32.97,1.16 33.44,1.26 33.91,1.35 34.38,1.43 34.85,1.51 35.39,1.58 35.78,1.61">
        <lane id="e20r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.49" width="3.50" shape="28.57,-0.19 28.89,-0.07 29.12,0.02 29.32,0.10 29.77,0.25 30.22,0.41 30.68,0.55 31.13,0.69 31.59,0.82 32.05,0.94 32.51,1.05 32.97,1.16 33.44,1.26 33.91,1.35 34.38,1.43 34.82,1.51"/>
    </edge>
    <edge id="e23" from="ring1" to="j9" priority="1" spreadType="center" shape="6.39,20.82 6.25,22.93 5.97,23.23 5.69,23.53 5.43,23.84 5.18,24.16 4.94,24.50 4.71,24.84 4.49,25.20 4.28,25.56 4.09,25.95 3.91,26.31 3.66,26.87">
        <lane id="e23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.91" width="3.98" shape="4.04,26.05 3.91,26.31 3.66,26.87"/>
    </edge>
    <edge id="e24" from="j10" to="j7" priority="1" shape="6.25,-30.30,0.06 6.40,-32.75,0.06">
        <lane id="e24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.95" width="3.50" shape="4.50,-30.41,0.06 4.56,-31.36,0.06"/>
    </edge>
    <edge id="e24r" from="j7" to="j10" priority="1" shape="6.40,-32.75,0.06 6.25,-30.30,0.06">
        <lane id="e24r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.95" width="3.15" shape="7.88,-31.16,0.06 7.82,-30.20,0.06"/>
    </edge>
    <edge id="e25r" from="j10" to="ring6" priority="1" spreadType="center" shape="8.70,-21.95 8.90,-21.53 9.10,-21.14 9.32,-20.77 9.55,-20.41 9.80,-20.04 10.10,-19.63 10.39,-19.24 10.67,-18.86 10.97,-18.48 11.27,-18.11 11.57,-17.74 11.20,-15.50">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.22" width="3.61" shape="8.70,-21.95 8.90,-21.53 9.10,-21.14 9.26,-20.87"/>
    </edge>
    <edge id="e26" from="j8" to="j2" priority="1" shape="76.68,6.43,0.14 67.53,5.79,0.14 62.88,5.48,0.14 60.37,5.31,0.14">
        <lane id="e26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.84" width="3.50" shape="76.56,8.18,0.14 67.41,7.54,0.14 62.76,7.23,0.14 61.75,7.16,0.14"/>
    </edge>
    <edge id="e26r" from="j2" to="j8" priority="1" shape="60.37,5.31,0.14 62.88,5.48,0.14 67.53,5.79,0.14 76.68,6.43,0.14">
        <lane id="e26r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.85" width="3.50" shape="61.98,3.67,0.14 63.00,3.73,0.14 67.65,4.04,0.14 76.80,4.68,0.14"/>
    </edge>
    <edge id="e4r" from="j11" to="ring4" priority="1" spreadType="center" shape="-20.08,-1.96 -19.63,-2.11 -19.42,-2.23 -18.98,-2.42 -18.58,-2.62 -18.17,-2.83 -17.87,-3.00 -17.46,-3.23 -17.06,-3.47 -16.66,-3.72 -16.27,-3.98 -15.87,-4.24 -15.49,-4.51 -15.11,-4.78 -14.73,-5.06 -12.63,-4.67">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.27" width="3.50" shape="-20.08,-1.96 -19.63,-2.11 -19.42,-2.23 -18.98,-2.42 -18.58,-2.62 -18.17,-2.83 -18.03,-2.91"/>
    </edge>
    <edge id="e5r_0" from="j13" to="j1" priority="1" spreadType="center" shape="27.24,6.69 27.06,6.77">
        <lane id="e5r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.87" shape="27.93,6.38 27.74,6.47"/>
    </edge>
    <edge id="e5r_1" from="j1" to="ring0" priority="1" spreadType="center" shape="35.04,3.46 34.85,3.53 29.16,5.81 28.74,6.01 28.37,6.20 28.01,6.41 27.66,6.63 27.30,6.87 26.90,7.17 26.51,7.45 26.13,7.74 25.75,8.03 25.38,8.33 25.01,8.64 24.64,8.94 22.45,8.58">
        <lane id="e5r_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.09" width="3.87" shape="29.69,5.60 29.16,5.81 28.74,6.01 28.37,6.20 28.01,6.41 27.82,6.53"/>
    </edge>
    <edge id="e6" from="j2" to="j4" priority="1" shape="60.37,5.31,0.14 58.68,5.19,0.14 58.18,5.15,0.14 57.18,5.07,0.14 56.19,4.99,0.14 55.19,4.90,0.14 54.19,4.81,0.14 53.20,4.71,0.14 52.70,4.67,0.14 51.71,4.56,0.14 49.86,4.37,0.14 48.87,4.27,0.14 48.37,4.23,0.14 47.37,4.14,0.14 46.38,4.05,0.14 45.88,4.00,0.14 44.88,3.92,0.14 43.88,3.84,0.14 41.89,3.70,0.14">
        <lane id="e6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.53" width="3.16" shape="58.76,6.78,0.14 58.56,6.77,0.14 58.05,6.72,0.14 57.05,6.64,0.14 56.06,6.56,0.14 55.05,6.47,0.14 54.04,6.38,0.14 53.05,6.28,0.14 52.54,6.24,0.14 51.54,6.13,0.14 49.70,5.94,0.14 48.72,5.84,0.14 48.23,5.80,0.14 47.23,5.71,0.14 46.23,5.62,0.14 45.74,5.57,0.14 44.75,5.49,0.14 43.76,5.42,0.14 43.29,5.38,0.14"/>
    </edge>
    <edge id="e6r" from="j4" to="j2" priority="1" shape="41.89,3.70,0.14 43.88,3.84,0.14 44.88,3.92,0.14 45.88,4.00,0.14 46.38,4.05,0.14 47.37,4.14,0.14 48.37,4.23,0.14 48.87,4.27,0.14 49.86,4.37,0.14 51.71,4.56,0.14 52.70,4.67,0.14 53.20,4.71,0.14 54.19,4.81,0.14 55.19,4.90,0.14 56.19,4.99,0.14 57.18,5.07,0.14 58.18,5.15,0.14 58.68,5.19,0.14 60.37,5.31,0.14">
        <lane id="e6r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.57" width="3.50" shape="43.49,2.06,0.14 44.01,2.09,0.14 45.02,2.18,0.14 46.03,2.26,0.14 46.54,2.31,0.14 47.53,2.40,0.14 48.52,2.49,0.14 49.03,2.53,0.14 50.04,2.63,0.14 51.89,2.82,0.14 52.88,2.93,0.14 53.36,2.97,0.14 54.36,3.07,0.14 55.35,3.16,0.14 56.34,3.25,0.14 57.32,3.33,0.14 58.32,3.41,0.14 58.81,3.44,0.14 59.00,3.46,0.14"/>
    </edge>
    <edge id="e8" from="j4" to="j5" priority="1" shape="41.89,3.70,0.14 40.15,3.59,0.14 39.65,3.56,0.14 39.15,3.53,0.14 36.80,3.42,0.14">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.66" width="3.42" shape="40.28,5.31,0.14 40.04,5.30,0.14 39.55,5.27,0.14 39.07,5.24,0.14 37.63,5.17,0.14"/>
    </edge>
    <edge id="e8r" from="j5" to="j4" priority="1" shape="36.80,3.42,0.14 39.15,3.53,0.14 39.65,3.56,0.14 40.15,3.59,0.14 41.89,3.70,0.14">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.67" width="3.50" shape="37.83,1.72,0.14 39.24,1.78,0.14 39.75,1.81,0.14 40.26,1.84,0.14 40.51,1.86,0.14"/>
    </edge>
    <edge id="e9" from="ring3" to="j11" priority="1" spreadType="center" shape="-13.62,5.45 -15.66,5.51 -15.97,5.28 -16.30,5.06 -16.63,4.85 -16.97,4.66 -17.32,4.48 -17.69,4.32 -18.06,4.17 -18.44,4.04 -19.54,3.71 -23.49,2.93 -23.68,2.89">
        <lane id="e9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.06" width="4.10" shape="-19.06,3.85 -19.54,3.71 -22.05,3.21"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="22.45,8.58 21.60,10.54 20.54,12.39 19.27,14.10 17.82,15.66 16.21,17.05 14.44,18.24 12.55,19.23 10.56,19.99 8.50,20.53 6.39,20.82">
        <lane id="ring0_1_0" index="0" speed="8.33" length="11.82" width="4.00" shape="20.34,12.67 19.27,14.10 17.82,15.66 16.21,17.05 14.44,18.24 12.55,19.23 11.14,19.77"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="6.39,20.82 3.97,20.87 1.56,20.60 -0.79,20.02 -3.05,19.15">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="4.00" shape="1.67,20.63 1.47,20.58"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-3.05,19.15 -5.03,18.08 -6.86,16.79 -8.53,15.28 -10.01,13.59 -11.27,11.73 -12.30,9.74 -13.09,7.63 -13.62,5.45">
        <lane id="ring2_3_0" index="0" speed="8.33" length="8.31" width="4.00" shape="-7.05,16.62 -8.53,15.28 -10.01,13.59 -11.27,11.73 -12.11,10.11"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-13.62,5.45 -13.87,3.41 -13.90,1.35 -13.70,-0.70 -13.27,-2.71 -12.63,-4.67">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-13.81,0.44 -13.79,0.24"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-12.63,-4.67 -11.80,-6.50 -10.78,-8.24 -9.58,-9.85 -8.21,-11.33 -6.69,-12.65 -5.04,-13.80 -3.27,-14.77 -1.41,-15.54 0.52,-16.11">
        <lane id="ring4_5_0" index="0" speed="8.33" length="8.63" width="4.00" shape="-10.53,-8.57 -9.58,-9.85 -8.21,-11.33 -6.69,-12.65 -5.04,-13.80 -4.17,-14.28"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="0.52,-16.11 2.66,-16.48 4.82,-16.61 6.98,-16.49 9.12,-16.12 11.20,-15.50">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="4.00" shape="5.92,-16.55 6.12,-16.54"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="11.20,-15.50 13.15,-14.67 14.99,-13.62 16.71,-12.38 18.27,-10.94 19.66,-9.34 20.86,-7.60 21.86,-5.72 22.64,-3.75 23.19,-1.70">
        <lane id="ring6_7_0" index="0" speed="8.33" length="9.88" width="4.00" shape="15.21,-13.46 16.71,-12.38 18.27,-10.94 19.66,-9.34 20.86,-7.60 21.65,-6.12"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="23.19,-1.70 23.50,0.36 23.59,2.45 23.43,4.53 23.05,6.58 22.45,8.58">
        <lane id="ring7_0_0" index="0" speed="8.33" length="0.20" width="4.00" shape="23.55,3.03 23.53,3.23"/>
    </edge>

    <junction id="j0" type="dead_end" x="-11.59" y="73.55" z="0.13" incLanes="e12r_0" intLanes="" shape="-11.59,73.55,0.13 -8.73,74.38,0.13 -11.59,73.55,0.13"/>
    <junction id="j1" type="priority" x="28.50" y="3.99" z="0.14" incLanes="e5r_0_0" intLanes=":j1_0_0" shape="30.59,7.32,0.14 29.02,3.78,0.14 30.35,7.42,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="5.87" y="-26.03" z="0.06" incLanes="e24r_0 e11_0" intLanes=":j10_0_0 :j10_1_0" shape="7.07,-21.17,0.06 10.33,-22.73,0.06 9.33,-25.31,0.06 9.18,-26.28,0.06 9.18,-27.29,0.06 9.39,-30.11,0.06 2.76,-30.51,0.06 2.39,-27.74,0.06 2.10,-26.79,0.06 1.29,-24.73,0.06 0.76,-23.20,0.06 4.92,-21.76,0.06 5.51,-22.70,0.06 5.85,-22.74,0.06 6.23,-22.50,0.06 6.63,-21.98,0.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="-24.47" y="0.66" z="0.12" incLanes="e9_0 e10r_0" intLanes=":j11_0_0 :j11_1_0" shape="-22.47,5.22,0.12 -21.63,1.21,0.12 -22.05,0.91,0.12 -21.84,0.69,0.12 -21.35,0.41,0.12 -20.58,0.08,0.12 -19.53,-0.30,0.12 -20.63,-3.62,0.12 -23.77,-2.64,0.12 -24.90,-2.39,0.12 -26.04,-2.28,0.12 -27.44,-2.28,0.12 -29.31,-2.37,0.12 -29.67,3.77,0.12 -26.98,4.09,0.12 -26.05,4.31,0.12 -25.13,4.58,0.12 -24.00,4.88,0.12">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j12" type="priority" x="35.18" y="5.06" incLanes="e20_0" intLanes=":j12_0_0" shape="37.09,6.89 37.27,3.43 33.39,3.36 33.32,6.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="priority" x="27.24" y="6.69" incLanes="e20_to_e5r_0_0" intLanes=":j13_0_0" shape="29.27,7.53 27.94,4.61 25.08,5.53 26.66,9.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="60.37" y="5.31" z="0.14" incLanes="e26_0 e6r_0" intLanes=":j2_0_0 :j2_1_0" shape="61.63,8.90,0.14 62.10,1.92,0.14 59.13,1.71,0.14 58.65,8.36,0.14 59.76,8.52,0.14 60.52,8.74,0.14 60.99,8.83,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j3" type="dead_end" x="-42.22" y="-0.27" z="0.12" incLanes="e10_0" intLanes="" shape="-42.22,-0.27,0.12 -42.41,3.02,0.12 -42.22,-0.27,0.12"/>
    <junction id="j4" type="priority" x="41.89" y="3.70" z="0.14" incLanes="e6_0 e8r_0" intLanes=":j4_0_0 :j4_1_0" shape="43.20,6.96,0.14 43.60,0.32,0.14 40.62,0.11,0.14 40.17,7.02,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="36.77" y="3.42" z="0.14" incLanes="e8_0 e20r_0" intLanes=":j5_0_0 :j5_1_0" shape="37.52,6.88,0.14 37.94,-0.03,0.14 36.42,-0.07,0.14 36.03,-0.10,0.14 35.55,-0.15,0.14 34.91,-0.25,0.14 34.56,6.76,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j6" type="dead_end" x="9.83" y="-74.67" z="0.06" incLanes="e17_0" intLanes="" shape="9.83,-74.67,0.06 6.35,-75.07,0.06 9.83,-74.67,0.06"/>
    <junction id="j7" type="priority" x="6.40" y="-32.75" z="0.06" incLanes="e17r_0 e24_0" intLanes=":j7_0_0 :j7_1_0" shape="9.99,-34.03,0.06 3.00,-34.46,0.06 2.81,-31.47,0.06 9.45,-31.06,0.06 9.61,-32.16,0.06 9.83,-32.92,0.06 9.92,-33.39,0.06">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j8" type="dead_end" x="76.68" y="6.43" z="0.14" incLanes="e26r_0" intLanes="" shape="76.68,6.43,0.14 76.92,2.94,0.14 76.68,6.43,0.14"/>
    <junction id="j9" type="priority" x="0.11" y="31.49" z="0.14" incLanes="e23_0 e12_0" intLanes=":j9_0_0 :j9_1_0" shape="5.48,27.68,0.14 1.84,26.06,0.14 0.97,27.57,0.14 0.61,27.80,0.14 0.32,27.68,0.14 0.08,27.20,0.14 -0.10,26.38,0.14 -4.02,26.96,0.14 -3.69,30.38,0.14 -3.78,31.59,0.14 -4.02,32.80,0.14 -4.41,34.23,0.14 -4.94,36.14,0.14 1.32,37.82,0.14 1.96,35.58,0.14 2.53,33.95,0.14 3.09,32.64,0.14 3.72,31.36,0.14 4.49,29.80,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="22.45" y="8.58" incLanes="e5r_1_0 ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="27.85,8.87 27.79,4.32 26.46,4.72 26.02,4.60 25.72,4.26 25.56,3.71 25.56,2.93 21.56,1.77 21.63,4.05 21.55,5.78 21.27,7.19 20.71,8.52 19.79,9.99 18.46,11.84 22.22,13.49 23.99,11.46 24.74,10.88 25.56,10.36 26.56,9.74">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="6.39" y="20.82" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="11.43,21.80 10.85,17.74 8.73,18.51 7.10,18.98 5.70,19.17 4.28,19.09 2.59,18.78 0.39,18.25 0.46,22.39 1.84,23.05 2.21,23.54 2.37,24.14 2.30,24.84 2.02,25.65 6.07,26.45 7.38,24.13 8.06,23.42 8.89,22.87 9.98,22.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-3.05" y="19.15" incLanes="ring1_2_0 e0r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="2.04,22.67 3.51,18.81 1.27,18.55 -0.41,18.29 -1.77,17.90 -3.02,17.26 -4.38,16.27 -6.07,14.81 -8.03,18.41 -6.22,20.21 -5.68,20.97 -5.26,21.83 -4.89,22.91 -4.47,24.36 -0.28,25.09 -0.18,23.62 0.13,23.13 0.60,22.81 1.23,22.65">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-13.62" y="5.45" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-14.11,10.60 -10.11,9.61 -11.14,7.58 -11.83,5.99 -12.19,4.59 -12.27,3.16 -12.07,1.44 -11.64,-0.79 -15.75,-0.31 -16.22,1.22 -16.68,1.67 -17.27,1.91 -18.01,1.94 -18.89,1.76 -19.23,5.94 -17.24,6.88 -16.35,7.58 -15.54,8.42 -14.80,9.41">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-12.63" y="-4.67" incLanes="e4r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="-8.67,-7.72 -12.39,-9.42 -14.15,-7.36 -14.87,-6.77 -15.67,-6.28 -16.66,-5.72 -17.98,-4.96 -18.08,-0.92 -16.71,-1.30 -16.26,-1.16 -15.97,-0.79 -15.82,-0.20 -15.84,0.61 -11.89,1.87 -11.89,-0.31 -11.76,-1.96 -11.44,-3.30 -10.87,-4.56 -9.97,-5.95">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="0.52" y="-16.11" incLanes="ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="7.14,-14.43 6.46,-18.52 5.10,-18.90 4.71,-19.30 4.53,-19.84 4.55,-20.52 4.77,-21.36 0.10,-21.83 -1.22,-19.31 -1.77,-18.47 -2.45,-17.75 -3.39,-17.04 -4.75,-16.24 -3.58,-12.32 -1.50,-13.45 0.13,-14.24 1.56,-14.71 3.03,-14.88 4.81,-14.78">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="11.20" y="-15.50" incLanes="e25r_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="14.41,-11.58 16.02,-15.34 14.02,-17.05 13.43,-17.81 12.91,-18.63 12.29,-19.62 11.40,-20.92 7.24,-20.83 7.59,-19.50 7.45,-19.05 7.11,-18.75 6.57,-18.58 5.81,-18.56 4.65,-14.60 6.86,-14.69 8.53,-14.61 9.89,-14.32 11.17,-13.75 12.60,-12.86">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="23.19" y="-1.70" incLanes="ring6_7_0" intLanes=":ring7_0_0 :ring7_1_0" shape="21.45,4.19 25.51,3.60 25.94,2.03 26.37,1.60 26.93,1.38 27.63,1.40 28.50,1.66 28.64,-2.04 26.30,-3.10 25.55,-3.67 24.94,-4.39 24.34,-5.35 23.63,-6.66 19.67,-5.58 20.68,-3.66 21.38,-2.16 21.78,-0.84 21.91,0.51 21.79,2.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e0r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e10r" to="e4r" fromLane="0" toLane="0" shape="-29.40,-0.94 -27.29,-1.05 -26.58,-0.99 -26.11,-0.97 -25.65,-0.95 -25.32,-0.95 -24.85,-0.97 -24.40,-0.99 -23.94,-1.03 -23.49,-1.09 -23.04,-1.16 -22.59,-1.24 -22.14,-1.33 -21.70,-1.44 -21.26,-1.56 -20.82,-1.70 -20.38,-1.84 -20.08,-1.96" via=":j11_1_0" dir="s" state="M"/>
    <connection from="e11" to="e24" fromLane="0" toLane="0" shape="2.84,-22.48 2.88,-22.56 3.06,-23.00 3.22,-23.42 3.37,-23.84 3.51,-24.27 3.64,-24.71 3.76,-25.14 3.88,-25.58 3.98,-26.03 4.05,-26.35 4.07,-26.46 4.16,-26.92 4.23,-27.38 4.36,-28.32 4.40,-28.88 4.50,-30.41" via=":j10_1_0" dir="s" state="M"/>
    <connection from="e12" to="e0r" fromLane="0" toLane="0" shape="-3.25,36.60 -2.71,34.57 -2.61,34.19 -2.54,33.93 -2.43,33.47 -2.34,33.01 -2.25,32.56 -2.17,32.10 -2.11,31.64 -2.05,31.18 -2.01,30.71 -1.98,30.25 -1.95,29.79 -1.94,29.32 -1.94,28.86 -1.94,28.40 -1.96,27.93 -1.99,27.47 -2.02,27.01 -2.07,26.55 -2.13,26.07 -2.06,26.67" via=":j9_1_0" dir="s" state="M"/>
    <connection from="e17r" to="e24r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e20" to="e20_to_e5r_0" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e20_to_e5r_0" to="e5r_0" fromLane="0" toLane="0" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e20r" to="e8r" fromLane="0" toLane="0" via=":j5_1_0" dir="s" state="M"/>
    <connection from="e23" to="e12r" fromLane="0" toLane="0" shape="3.66,26.87 3.33,27.57 3.13,28.01 2.93,28.46 2.73,28.91 2.54,29.37 2.35,29.82 2.16,30.28 1.98,30.73 1.80,31.19 1.63,31.65 1.46,32.12 1.29,32.58 1.13,33.05 1.01,33.42 0.98,33.51 0.83,33.99 0.69,34.46 0.55,34.93 0.42,35.41 -0.12,37.44" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e24" to="e17" fromLane="0" toLane="0" via=":j7_1_0" dir="s" state="M"/>
    <connection from="e24r" to="e25r" fromLane="0" toLane="0" shape="7.82,-30.20 7.81,-28.65 7.78,-28.09 7.72,-27.20 7.70,-26.75 7.70,-26.30 7.71,-26.14 7.72,-25.88 7.75,-25.44 7.81,-25.00 7.88,-24.57 7.96,-24.14 8.07,-23.72 8.19,-23.30 8.32,-22.88 8.48,-22.45 8.70,-21.95" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e25r" to="ring6_7" fromLane="0" toLane="0" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e26" to="e6" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e4r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e5r_0" to="e5r_1" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e5r_1" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e6" to="e8" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e6r" to="e26r" fromLane="0" toLane="0" via=":j2_1_0" dir="s" state="M"/>
    <connection from="e8" to="e20" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e8r" to="e6r" fromLane="0" toLane="0" via=":j4_1_0" dir="s" state="M"/>
    <connection from="e9" to="e10" fromLane="0" toLane="0" shape="-22.05,3.21 -19.85,3.62 -20.32,3.49 -20.79,3.36 -21.26,3.24 -21.73,3.13 -22.20,3.02 -22.68,2.91 -23.15,2.82 -23.63,2.72 -24.11,2.64 -24.59,2.56 -25.07,2.49 -25.46,2.44 -25.54,2.43 -26.03,2.37 -26.52,2.32 -27.00,2.28 -27.49,2.25 -29.58,2.13" via=":j11_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e23" fromLane="0" toLane="0" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e9" fromLane="0" toLane="0" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="e11" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_7" to="e20r" fromLane="0" toLane="0" via=":ring7_0_0" dir="r" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j1_0" to="e5r_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e25r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_1" to="e4r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e20_to_e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_1" to="e26r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_1" to="e6r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_1" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e24r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_1" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_1" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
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
