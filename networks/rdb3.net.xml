<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:28.357785+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb3/rdb3.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb3/rdb3.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb3/rdb3.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb3.net.xml.fm5n0zln.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-49.79,-68.85,50.57,28.47" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.394037927318 +lon_0=10.73642971457371 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.96" width="3.28" shape="7.68,4.81 4.81,4.11"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="3.50" shape="-29.19,17.82 -29.24,17.88"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.58" width="3.29" shape="-7.59,-25.84 -7.70,-25.08 -7.71,-24.56 -7.66,-24.03 -7.61,-23.26"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.59" width="2.90" shape="-7.03,-28.57 -7.55,-26.03"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.69" width="3.32" shape="-14.88,-23.64 -14.08,-25.13 -13.57,-26.17 -13.19,-27.26 -12.77,-28.89"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.80" width="3.08" shape="-0.31,-63.41 -0.78,-61.37 -0.91,-60.78 -1.25,-59.33 -1.67,-57.52 -1.89,-56.55 -2.22,-55.09 -2.43,-54.12 -2.76,-52.66 -2.97,-51.69 -3.18,-50.72 -3.39,-49.74 -3.60,-48.77 -3.91,-47.30 -4.09,-46.45 -4.29,-45.48 -4.48,-44.50 -4.67,-43.53 -4.86,-42.55 -5.04,-41.57 -5.22,-40.60 -5.48,-39.13 -5.64,-38.15 -5.80,-37.17 -6.03,-35.69 -6.11,-35.20 -6.26,-34.22"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.26" width="3.50" shape="-11.42,-34.95 -10.94,-36.82 -10.69,-37.80 -10.31,-39.25 -10.05,-40.23 -9.66,-41.68 -9.39,-42.65 -9.13,-43.62 -8.86,-44.59 -8.45,-46.04 -8.17,-47.01 -7.68,-48.70 -7.54,-49.17 -7.27,-50.13 -7.00,-51.09 -6.74,-52.05 -6.61,-52.52 -6.35,-53.48 -6.22,-53.96 -5.97,-54.92 -5.85,-55.40 -5.60,-56.37 -5.35,-57.33 -5.11,-58.29 -4.88,-59.26 -4.65,-60.22 -4.53,-60.70 -4.30,-61.67 -4.19,-62.16 -3.71,-64.21"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.31" width="3.33" shape="33.49,11.65 31.54,10.85 31.08,10.69 30.61,10.53 30.14,10.38 29.68,10.22 29.21,10.07 28.74,9.92 28.27,9.77 27.80,9.62 27.33,9.48 26.86,9.33 26.39,9.19 25.92,9.05 25.45,8.91 24.97,8.77 24.50,8.64 24.03,8.50 23.55,8.37 23.08,8.24 22.60,8.11 22.12,7.99 21.65,7.86 21.17,7.74 20.69,7.62 20.22,7.50 14.83,6.19 14.35,6.08 13.88,5.97 13.40,5.87 12.92,5.76 12.44,5.66 12.04,5.59"/>
    </edge>
    <edge id=":j15_1" function="internal">
        <lane id=":j15_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.11" width="4.05" shape="13.05,0.02 13.62,0.25 16.28,1.24 16.74,1.41 17.67,1.76 18.13,1.93 19.06,2.29 19.98,2.65 20.90,3.01 21.82,3.37 22.28,3.55 23.20,3.91 24.13,4.27 24.59,4.44 25.51,4.79 30.79,6.57 32.78,7.23 34.78,7.84"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.28" width="3.50" shape="-32.07,11.81 -31.90,11.59"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.20" shape="-44.38,-11.60 -44.52,-11.63"/>
    </edge>
    <edge id=":j5_1" function="internal">
        <lane id=":j5_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.20" shape="-43.70,-14.73 -43.55,-14.69"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.34" width="3.85" shape="3.56,-3.72 5.09,-2.67 6.27,-2.15 7.53,-1.82 9.35,-1.32"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.08" shape="-6.38,-33.34 -6.42,-33.04"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="3.32" shape="-11.75,-33.62 -11.74,-33.64"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.18" width="3.50" shape="-26.17,14.82 -27.79,16.28"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.21" width="4.00" shape="1.23,4.42 -1.48,4.86 -3.37,5.19 -5.10,5.87 -7.31,7.39"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="10.00" width="4.00" shape="-1.83,-0.58 -2.62,2.23 -3.56,4.04 -5.01,5.54 -7.31,7.39"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.40" width="3.84" shape="-14.00,9.88 -16.72,10.42 -18.55,10.97 -20.30,11.75 -22.81,12.99"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="8.33" length="10.26" width="4.00" shape="-14.00,9.88 -16.38,10.03 -18.77,9.63 -21.19,8.68 -23.62,7.19"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="9.80" width="4.00" shape="-23.78,7.07 -26.02,5.29 -27.29,3.75 -28.11,1.88 -28.97,-0.89"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.02" length="9.26" width="4.00" shape="-29.84,8.00 -28.78,5.48 -28.26,3.61 -28.31,1.72 -28.97,-0.89"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.35" length="8.77" width="3.20" shape="-29.03,-1.16 -29.59,-3.37 -30.61,-5.23 -32.09,-6.74 -34.03,-7.88"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="8.40" width="4.00" shape="-29.03,-1.16 -29.42,-3.63 -29.58,-5.38 -29.30,-7.06 -28.33,-9.30"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.00" width="4.00" shape="-31.51,-13.40 -28.86,-13.74 -27.03,-14.01 -25.29,-14.58 -22.94,-15.79"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="8.46" width="4.00" shape="-28.24,-9.48 -27.13,-11.73 -26.23,-13.25 -25.02,-14.46 -22.94,-15.79"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.31" width="3.63" shape="-21.76,-16.46 -19.41,-17.87 -17.92,-19.07 -16.74,-20.57 -15.30,-22.91"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="10.09" width="4.00" shape="-21.76,-16.46 -19.15,-17.82 -17.14,-18.37 -15.04,-18.27 -12.15,-17.63"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.13" width="4.00" shape="-7.33,-20.81 -6.78,-18.16 -6.28,-16.36 -5.49,-14.68 -4.09,-12.37"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="9.84" width="4.00" shape="-11.95,-17.58 -9.15,-16.86 -7.25,-16.05 -5.74,-14.71 -4.09,-12.37"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.46" width="3.63" shape="-3.08,-10.78 -1.54,-8.44 -0.33,-6.94 1.10,-5.64 3.31,-3.92"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="8.33" length="10.46" width="4.00" shape="-3.08,-10.78 -2.00,-8.58 -1.43,-6.16 -1.36,-3.53 -1.80,-0.68"/>
    </edge>

    <edge id="e1" from="ring3" to="j5" priority="1" spreadType="center" shape="-29.26,-5.56 -31.22,-6.04 -31.48,-6.32 -31.76,-6.58 -32.06,-6.83 -32.37,-7.05 -32.70,-7.26 -33.08,-7.46 -34.22,-7.97 -34.63,-8.20 -35.03,-8.43 -35.44,-8.65 -35.86,-8.86 -36.28,-9.05 -36.71,-9.24 -37.05,-9.38 -39.15,-10.12 -41.16,-10.73 -42.13,-10.99 -43.17,-11.27 -44.38,-11.60">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.04" width="3.20" shape="-34.03,-7.88 -34.22,-7.97 -34.63,-8.20 -35.03,-8.43 -35.44,-8.65 -35.86,-8.86 -36.28,-9.05 -36.71,-9.24 -37.05,-9.38 -39.15,-10.12 -41.16,-10.73 -42.13,-10.99 -43.17,-11.27 -44.38,-11.60"/>
    </edge>
    <edge id="e10" from="j5" to="j1" priority="1">
        <lane id="e10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.88" width="3.20" shape="-44.52,-11.63 -50.20,-13.15"/>
    </edge>
    <edge id="e10r" from="j1" to="j5" priority="1">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.88" width="3.20" shape="-49.38,-16.25 -43.70,-14.73"/>
    </edge>
    <edge id="e11" from="j13" to="j8" priority="1" shape="-11.34,-27.76 -11.28,-27.99 -11.16,-28.47 -11.04,-28.96 -10.93,-29.44 -10.83,-29.93 -10.74,-30.43 -10.67,-30.78 -10.58,-31.27 -10.47,-31.76 -10.37,-32.25 -10.26,-32.73 -10.14,-33.22">
        <lane id="e11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.84" width="3.32" shape="-12.77,-28.89 -12.66,-29.34 -12.55,-29.79 -12.46,-30.24 -12.37,-30.74 -12.30,-31.09 -12.21,-31.60 -12.09,-32.11 -11.99,-32.60 -11.88,-33.11 -11.75,-33.62"/>
    </edge>
    <edge id="e12r" from="j11" to="ring6" priority="1" spreadType="center" shape="-7.62,-24.57 -7.69,-24.11 -7.62,-23.66 -7.61,-23.17 -7.59,-22.72 -7.55,-22.26 -7.50,-21.81 -7.43,-21.37 -7.35,-20.92 -7.26,-20.48 -7.15,-20.05 -7.03,-19.62 -6.90,-19.19 -6.76,-18.77 -6.61,-18.36 -6.45,-17.95 -6.27,-17.54 -6.14,-17.25 -7.04,-15.32">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.47" width="3.29" shape="-7.61,-23.26 -7.59,-22.72 -7.55,-22.26 -7.50,-21.81 -7.43,-21.37 -7.35,-20.92 -7.33,-20.81"/>
    </edge>
    <edge id="e14r" from="j0" to="ring0" priority="1" spreadType="center" shape="5.56,4.26 5.21,4.18 4.77,4.10 4.32,4.03 3.85,3.97 3.43,4.17 2.95,4.19 2.49,4.23 2.04,4.29 1.59,4.35 1.14,4.44 0.70,4.54 0.26,4.65 -0.18,4.77 -0.60,4.91 -1.04,5.06 -1.33,5.17 -1.78,5.34 -2.23,5.52 -4.24,4.48">
        <lane id="e14r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.65" width="3.28" shape="4.81,4.11 4.32,4.03 3.85,3.97 3.43,4.17 2.95,4.19 2.49,4.23 2.04,4.29 1.59,4.35 1.23,4.42"/>
    </edge>
    <edge id="e16" from="ring7" to="j6" priority="1" spreadType="center" shape="-1.59,-6.67 0.52,-6.67 0.83,-6.32 1.14,-5.98 1.46,-5.64 1.79,-5.30 2.13,-4.97 2.24,-4.85 2.58,-4.54 2.90,-4.25 3.24,-3.97 3.59,-3.70 3.95,-3.44 4.32,-3.19 4.70,-2.96 5.06,-2.76 4.86,-2.59 5.14,-2.49 5.58,-2.32 6.00,-2.19 6.44,-2.05 7.16,-1.85">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="3.63" shape="3.31,-3.92 3.56,-3.72"/>
    </edge>
    <edge id="e17r" from="j14" to="j7" priority="1" shape="-7.78,-34.44 -7.92,-33.45">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.90" width="3.08" shape="-6.26,-34.22 -6.38,-33.34"/>
    </edge>
    <edge id="e18" from="j15" to="j2" priority="1" shape="34.13,9.76 35.87,10.35 37.29,10.83 38.72,11.31 42.06,12.41 43.01,12.73 44.43,13.21 45.38,13.53 46.80,14.01 48.21,14.51 49.16,14.84 50.57,15.34">
        <lane id="e18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.39" width="4.05" shape="34.78,7.84 36.52,8.43 37.94,8.91 39.36,9.39 42.70,10.49 43.66,10.81 45.08,11.29 46.03,11.61 47.46,12.10 48.88,12.60 49.83,12.93 51.25,13.43"/>
    </edge>
    <edge id="e18r" from="j2" to="j15" priority="1" shape="50.57,15.34 49.16,14.84 48.21,14.51 46.80,14.01 45.38,13.53 44.43,13.21 43.01,12.73 42.06,12.41 38.72,11.31 37.29,10.83 35.87,10.35 34.13,9.76">
        <lane id="e18r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.33" width="3.99" shape="49.90,17.22 48.50,16.72 47.55,16.39 46.15,15.90 44.74,15.42 43.79,15.10 42.37,14.62 41.43,14.30 38.09,13.20 36.65,12.72 35.23,12.24 33.49,11.65"/>
    </edge>
    <edge id="e19" from="ring1" to="j9" priority="1" spreadType="center" shape="-18.47,9.60 -19.37,11.67 -19.93,11.85 -20.35,11.99 -20.78,12.13 -21.20,12.29 -21.62,12.45 -22.03,12.63 -22.44,12.81 -22.85,13.01 -23.26,13.21 -23.66,13.42 -24.06,13.65 -24.45,13.88 -24.84,14.13 -25.24,14.39 -25.36,14.47 -25.54,14.24 -25.80,14.47 -26.17,14.82">
        <lane id="e19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.11" width="3.84" shape="-22.81,12.99 -23.26,13.21 -23.66,13.42 -24.06,13.65 -24.45,13.88 -24.84,14.13 -25.24,14.39 -25.36,14.47 -25.54,14.24 -25.80,14.47 -26.17,14.82"/>
    </edge>
    <edge id="e1r" from="j5" to="ring4" priority="1" spreadType="center" shape="-43.55,-14.69 -42.34,-14.36 -41.45,-14.13 -40.96,-14.00 -40.30,-13.84 -39.83,-13.72 -39.37,-13.62 -38.91,-13.51 -38.34,-13.39 -37.86,-13.32 -37.38,-13.26 -36.90,-13.22 -36.42,-13.19 -35.94,-13.16 -35.47,-13.15 -34.99,-13.15 -34.51,-13.15 -34.03,-13.17 -33.55,-13.20 -33.07,-13.23 -32.77,-13.26 -32.60,-13.27 -32.12,-13.32 -31.65,-13.38 -31.18,-13.45 -30.70,-13.52 -30.54,-13.55 -30.24,-13.60 -29.88,-13.66 -29.42,-13.75 -28.96,-13.85 -28.51,-13.95 -28.07,-14.05 -26.14,-12.95">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.22" width="3.20" shape="-43.55,-14.69 -42.34,-14.36 -41.45,-14.13 -40.96,-14.00 -40.30,-13.84 -39.83,-13.72 -39.37,-13.62 -38.91,-13.51 -38.34,-13.39 -37.86,-13.32 -37.38,-13.26 -36.90,-13.22 -36.42,-13.19 -35.94,-13.16 -35.47,-13.15 -34.99,-13.15 -34.51,-13.15 -34.03,-13.17 -33.55,-13.20 -33.07,-13.23 -32.77,-13.26 -32.60,-13.27 -32.12,-13.32 -31.65,-13.38 -31.51,-13.40"/>
    </edge>
    <edge id="e20" from="j6" to="j15" priority="1" shape="8.11,0.32 8.59,0.46 9.07,0.61 9.54,0.76 10.02,0.92 10.49,1.09 10.96,1.26 11.42,1.44 11.89,1.63 12.90,2.04">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.93" width="3.85" shape="9.35,-1.32 9.65,-1.23 10.14,-1.07 10.65,-0.90 11.14,-0.72 11.64,-0.54 12.13,-0.35 12.61,-0.15 13.05,0.02"/>
    </edge>
    <edge id="e21" from="j10" to="j17" priority="1" spreadType="center" shape="-29.24,17.88 -39.84,28.47">
        <lane id="e21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.98" width="3.50" customShape="1" shape="-29.24,17.88 -39.84,28.47"/>
    </edge>
    <edge id="e24r" from="j7" to="j12" priority="1" shape="-7.93,-33.35 -8.11,-32.04 -8.25,-31.05 -8.40,-29.87 -8.47,-29.38 -8.54,-28.88 -8.62,-28.39 -8.70,-27.90 -8.78,-27.40">
        <lane id="e24r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.51" width="3.08" shape="-6.42,-33.04 -6.58,-31.83 -6.72,-30.85 -6.87,-29.67 -6.95,-29.16 -7.03,-28.57"/>
    </edge>
    <edge id="e25" from="j8" to="j14" priority="1" shape="-10.13,-33.24 -9.74,-34.83">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.36" width="3.32" shape="-11.74,-33.64 -11.42,-34.95"/>
    </edge>
    <edge id="e26" from="j9" to="j10" priority="1">
        <lane id="e26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.08" width="3.50" shape="-27.79,16.28 -29.19,17.82"/>
    </edge>
    <edge id="e27r" from="j12" to="j11" priority="1" shape="-8.80,-27.31 -9.18,-25.18">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="2.90" shape="-7.55,-26.03 -7.59,-25.84"/>
    </edge>
    <edge id="e28" from="ring5" to="j13" priority="1" spreadType="center" shape="-17.48,-17.88 -17.45,-19.93 -17.16,-20.28 -16.87,-20.63 -16.59,-21.00 -16.49,-21.13 -16.21,-21.51 -15.95,-21.89 -15.69,-22.28 -15.44,-22.67 -15.20,-23.07 -14.97,-23.47 -14.75,-23.88 -14.54,-24.30 -14.33,-24.72 -14.16,-25.11 -14.02,-25.02 -13.93,-25.28 -13.78,-25.75 -13.64,-26.20 -13.52,-26.64 -13.49,-26.78">
        <lane id="e28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.84" width="3.63" shape="-15.30,-22.91 -15.20,-23.07 -14.97,-23.47 -14.88,-23.64"/>
    </edge>
    <edge id="e2r" from="j15" to="j0" priority="1" shape="12.34,3.95 11.84,3.86 11.35,3.77 10.86,3.69 9.25,3.43 8.76,3.34 8.27,3.24 7.78,3.13 7.36,3.02">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.43" width="3.33" shape="12.05,5.59 11.54,5.50 11.07,5.41 10.59,5.33 8.98,5.07 8.44,4.97 7.92,4.87 7.68,4.81"/>
    </edge>
    <edge id="e4r" from="j4" to="ring2" priority="1" spreadType="center" shape="-31.90,11.59 -30.87,10.24 -30.58,9.85 -30.68,9.70 -30.44,9.28 -30.24,8.88 -30.04,8.47 -29.86,8.05 -29.70,7.63 -29.54,7.21 -29.40,6.79 -29.28,6.36 -29.16,5.93 -29.05,5.43 -28.95,4.96 -28.87,4.52 -27.32,3.19">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.26" width="3.50" shape="-31.90,11.59 -30.87,10.24 -30.58,9.85 -30.68,9.70 -30.44,9.28 -30.24,8.88 -30.04,8.47 -29.84,8.00"/>
    </edge>
    <edge id="e8" from="j3" to="j14" priority="1" shape="-0.84,-68.85 -1.05,-67.91 -1.39,-66.45 -2.01,-63.81">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.19" width="3.50" shape="0.87,-68.47 0.66,-67.52 0.31,-66.05 -0.31,-63.41"/>
    </edge>
    <edge id="e8r" from="j14" to="j3" priority="1" shape="-2.01,-63.81 -1.39,-66.45 -1.05,-67.91 -0.84,-68.85">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.16" width="3.50" shape="-3.71,-64.21 -3.09,-66.85 -2.76,-68.30 -2.55,-69.23"/>
    </edge>
    <edge id="e9r" from="j16" to="j4" priority="1" spreadType="center" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.62" width="3.50" customShape="1" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="-4.24,4.48 -5.77,6.17 -7.56,7.59 -9.55,8.70 -11.69,9.47 -13.93,9.88 -16.21,9.93 -18.47,9.60">
        <lane id="ring0_1_0" index="0" speed="8.33" length="7.22" width="4.00" shape="-7.31,7.39 -7.56,7.59 -9.55,8.70 -11.69,9.47 -14.00,9.88"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="-18.47,9.60 -20.61,8.93 -22.61,7.92 -24.43,6.60 -26.01,5.02 -27.32,3.19">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-23.62,7.19 -23.78,7.07"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-27.32,3.19 -28.34,1.15 -29.01,-1.03 -29.32,-3.28 -29.26,-5.56">
        <lane id="ring2_3_0" index="0" speed="8.33" length="0.28" width="4.00" shape="-28.97,-0.89 -29.01,-1.03 -29.03,-1.16"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-29.26,-5.56 -28.89,-7.56 -28.24,-9.49 -27.32,-11.30 -26.14,-12.95">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-28.33,-9.30 -28.24,-9.48"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-26.14,-12.95 -24.74,-14.43 -23.13,-15.68 -21.36,-16.69 -19.47,-17.43 -17.48,-17.88">
        <lane id="ring4_5_0" index="0" speed="8.33" length="1.36" width="4.00" shape="-22.94,-15.79 -21.76,-16.46"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="-17.48,-17.88 -15.28,-18.05 -13.09,-17.86 -10.94,-17.34 -8.91,-16.48 -7.04,-15.32">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-12.15,-17.63 -11.95,-17.58"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="-7.04,-15.32 -5.45,-13.96 -4.09,-12.37 -2.97,-10.61 -2.14,-8.69 -1.59,-6.67">
        <lane id="ring6_7_0" index="0" speed="8.33" length="1.88" width="4.00" shape="-4.09,-12.37 -3.08,-10.78"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="-1.59,-6.67 -1.35,-4.33 -1.50,-1.97 -2.04,0.32 -2.97,2.50 -4.24,4.48">
        <lane id="ring7_0_0" index="0" speed="8.33" length="0.10" width="4.00" shape="-1.80,-0.68 -1.83,-0.58"/>
    </edge>

    <junction id="j0" type="priority" x="7.36" y="3.02" incLanes="e2r_0" intLanes=":j0_0_0" shape="7.26,6.43 8.10,3.20 5.17,2.51 4.44,5.71 5.53,5.93 5.89,6.04 6.24,6.15 6.67,6.28">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="-49.79" y="-14.70" incLanes="e10_0" intLanes="" shape="-49.79,-14.70 -50.62,-11.61 -49.79,-14.70"/>
    <junction id="j10" type="priority" x="-30.48" y="16.64" incLanes="e26_0" intLanes=":j10_0_0" shape="-27.86,18.96 -30.44,16.60 -30.52,16.68 -28.04,19.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="-9.18" y="-25.18" incLanes="e27r_0" intLanes=":j11_0_0" shape="-6.09,-25.97 -8.95,-26.48 -9.15,-25.39 -9.21,-25.01 -9.24,-24.62 -9.26,-24.15 -9.26,-23.52 -5.96,-23.01 -6.08,-24.11 -6.15,-24.50 -6.19,-24.88 -6.18,-25.35">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j12" type="priority" x="-8.78" y="-27.40" incLanes="e24r_0" intLanes=":j12_0_0" shape="-5.51,-28.33 -8.55,-28.81 -9.05,-25.90 -6.20,-25.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="priority" x="-11.34" y="-27.76" incLanes="e28_0" intLanes=":j13_0_0" shape="-11.16,-28.47 -14.37,-29.31 -14.63,-28.44 -14.76,-28.16 -15.07,-27.55 -15.27,-27.09 -14.55,-20.73 -12.83,-23.37 -12.33,-24.37 -11.95,-25.41 -11.59,-26.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="-5.87" y="-49.12" incLanes="e8_0 e25_0" intLanes=":j14_0_0 :j14_1_0" shape="1.40,-63.01 -5.42,-64.61 -13.07,-35.19 -4.73,-34.01 -3.79,-40.25 -2.97,-44.84 -2.16,-48.60 -1.24,-52.34 -0.09,-56.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="23.23" y="5.90" incLanes="e18r_0 e20_0" intLanes=":j15_0_0 :j15_1_0" shape="32.85,13.54 35.43,5.92 13.40,-1.91 11.75,7.23 16.35,8.13 19.72,8.94 22.45,9.79 25.15,10.76 28.42,11.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j16" type="dead_end" x="-43.22" y="25.45" incLanes="" intLanes="" shape="-41.87,26.56 -44.57,24.34"/>
    <junction id="j17" type="dead_end" x="-39.84" y="28.47" incLanes="e21_0" intLanes="" shape="-38.60,29.71 -41.08,27.23"/>
    <junction id="j2" type="dead_end" x="50.57" y="15.34" incLanes="e18_0" intLanes="" shape="50.57,15.34 51.92,11.52 50.57,15.34"/>
    <junction id="j3" type="dead_end" x="-0.84" y="-68.85" incLanes="e8r_0" intLanes="" shape="-0.84,-68.85 -4.26,-69.61 -0.84,-68.85"/>
    <junction id="j4" type="priority" x="-30.60" y="12.77" incLanes="e9r_0" intLanes=":j4_0_0" shape="-30.51,12.65 -33.29,10.52 -33.45,10.73 -30.70,12.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="-44.11" y="-13.18" incLanes="e1_0 e10r_0" intLanes=":j5_0_0 :j5_1_0" shape="-44.74,-10.04 -43.05,-16.21 -43.36,-16.29 -45.01,-10.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="8.09" y="0.31" incLanes="e16_0" intLanes=":j6_0_0" shape="8.82,0.53 9.89,-3.17 8.96,-3.29 8.61,-3.26 8.27,-3.25 7.88,-3.32 7.39,-3.54 0.66,-3.86 3.27,-1.60 4.33,-0.98 5.48,-0.51 6.91,-0.05">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-7.92" y="-33.45" incLanes="e17r_0" intLanes=":j7_0_0" shape="-4.86,-33.12 -7.91,-33.55 -7.94,-33.25 -4.89,-32.83">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-10.14" y="-33.22" incLanes="e11_0" intLanes=":j8_0_0" shape="-10.13,-33.24 -13.35,-34.03 -10.14,-33.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-28.70" y="14.69" incLanes="e19_0" intLanes=":j9_0_0" shape="-25.62,14.14 -21.05,10.05 -23.57,12.35 -24.83,12.75 -26.15,13.12 -27.55,13.79 -29.08,15.10 -26.49,17.46 -25.57,16.19 -25.35,15.61 -25.28,15.08 -25.37,14.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="-4.24" y="4.48" incLanes="e14r_0 ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="0.61,6.25 1.83,2.66 0.53,2.57 0.14,2.29 -0.08,1.85 -0.14,1.26 -0.03,0.51 -3.61,-1.73 -4.77,1.60 -5.57,2.98 -6.51,4.18 -7.60,5.19 -8.83,6.01 -5.81,8.76 -3.67,7.33 -2.81,7.00 -1.90,6.78 -0.79,6.57">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="-18.47" y="9.60" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="-14.28,11.89 -13.71,7.81 -17.28,7.95 -18.92,7.61 -20.46,7.00 -21.90,6.12 -23.24,4.96 -24.56,8.98 -23.63,9.97 -23.53,10.45 -23.68,10.91 -24.06,11.36 -24.69,11.80 -20.86,14.22 -18.53,13.01 -17.70,12.56 -16.84,12.21 -15.76,11.99">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-27.32" y="3.19" incLanes="ring1_2_0 e4r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-25.20,8.51 -21.80,6.03 -24.47,3.65 -25.47,2.37 -26.24,1.04 -26.78,-0.36 -27.10,-1.82 -30.78,0.01 -30.19,2.44 -30.18,3.34 -30.34,4.23 -30.68,5.28 -31.20,6.65 -28.51,9.33 -27.63,8.18 -27.10,7.93 -26.52,7.91 -25.89,8.10">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-29.26" y="-5.56" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-25.66,-10.14 -29.75,-10.93 -30.83,-9.50 -31.45,-9.14 -32.13,-9.02 -32.87,-9.14 -33.66,-9.49 -34.39,-6.29 -32.77,-5.17 -32.15,-4.39 -31.66,-3.47 -31.29,-2.41 -31.05,-1.20 -26.94,-1.11 -27.67,-4.49 -27.58,-5.74 -27.21,-6.97 -26.57,-8.37">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-26.14" y="-12.95" incLanes="e1r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="-21.43,-14.35 -24.42,-17.21 -26.53,-15.89 -27.38,-15.63 -28.28,-15.49 -29.38,-15.36 -30.80,-15.13 -32.22,-11.70 -30.81,-11.56 -30.41,-11.25 -30.21,-10.77 -30.21,-10.13 -30.41,-9.32 -26.97,-6.92 -25.97,-9.86 -25.15,-11.16 -24.12,-12.34 -22.88,-13.40">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="-17.48" y="-17.88" incLanes="ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="-11.64,-15.45 -11.93,-19.64 -13.28,-20.26 -13.62,-20.72 -13.75,-21.28 -13.65,-21.93 -13.33,-22.68 -17.29,-23.15 -18.75,-21.06 -19.36,-20.40 -20.06,-19.82 -20.97,-19.23 -22.24,-18.49 -21.29,-14.43 -17.92,-15.85 -16.28,-16.15 -14.68,-16.18 -13.11,-15.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="-7.04" y="-15.32" incLanes="e12r_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="-5.46,-10.79 -2.77,-13.90 -4.26,-15.97 -4.62,-16.80 -4.87,-17.69 -5.12,-18.78 -5.49,-20.22 -9.10,-21.38 -9.16,-20.04 -9.43,-19.64 -9.87,-19.41 -10.46,-19.35 -11.23,-19.47 -13.41,-15.88 -10.31,-15.12 -8.93,-14.39 -7.66,-13.43 -6.50,-12.23">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="-1.59" y="-6.67" incLanes="ring6_7_0" intLanes=":ring7_0_0 :ring7_1_0" shape="-3.90,-0.49 0.30,-0.87 0.84,-2.08 1.24,-2.37 1.72,-2.44 2.27,-2.30 2.95,-1.92 3.68,-5.99 0.83,-8.33 0.18,-9.02 -0.44,-9.96 -1.10,-11.33 -5.09,-10.22 -3.83,-7.36 -3.52,-5.79 -3.44,-4.12 -3.56,-2.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e1" to="e10" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e10r" to="e1r" fromLane="0" toLane="0" via=":j5_1_0" dir="s" state="M"/>
    <connection from="e11" to="e25" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e12r" to="ring6_7" fromLane="0" toLane="0" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e14r" to="ring0_1" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e16" to="e20" fromLane="0" toLane="0" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e17r" to="e24r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e18r" to="e2r" fromLane="0" toLane="0" shape="33.49,11.65 31.54,10.85 31.08,10.69 30.61,10.53 30.14,10.38 29.68,10.22 29.21,10.07 28.74,9.92 28.27,9.77 27.80,9.62 27.33,9.48 26.86,9.33 26.39,9.19 25.92,9.05 25.45,8.91 24.97,8.77 24.50,8.64 24.03,8.50 23.55,8.37 23.08,8.24 22.60,8.11 22.12,7.99 21.65,7.86 21.17,7.74 20.69,7.62 20.22,7.50 14.83,6.19 14.35,6.08 13.88,5.97 13.40,5.87 12.92,5.76 12.44,5.66 12.05,5.59" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e19" to="e26" fromLane="0" toLane="0" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e1r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e20" to="e18" fromLane="0" toLane="0" shape="13.05,0.02 13.62,0.25 16.28,1.24 16.74,1.41 17.67,1.76 18.13,1.93 19.06,2.29 19.98,2.65 20.90,3.01 21.82,3.37 22.28,3.55 23.20,3.91 24.13,4.27 24.59,4.44 25.51,4.79 30.79,6.57 32.78,7.23 34.78,7.84" via=":j15_1_0" dir="s" state="M"/>
    <connection from="e24r" to="e27r" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e25" to="e8r" fromLane="0" toLane="0" shape="-11.42,-34.95 -10.94,-36.82 -10.69,-37.80 -10.31,-39.25 -10.05,-40.23 -9.66,-41.68 -9.39,-42.65 -9.13,-43.62 -8.86,-44.59 -8.45,-46.04 -8.17,-47.01 -7.68,-48.70 -7.54,-49.17 -7.27,-50.13 -7.00,-51.09 -6.74,-52.05 -6.61,-52.52 -6.35,-53.48 -6.22,-53.96 -5.97,-54.92 -5.85,-55.40 -5.60,-56.37 -5.35,-57.33 -5.11,-58.29 -4.88,-59.26 -4.65,-60.22 -4.53,-60.70 -4.30,-61.67 -4.19,-62.16 -3.71,-64.21" via=":j14_1_0" dir="s" state="M"/>
    <connection from="e26" to="e21" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e27r" to="e12r" fromLane="0" toLane="0" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e28" to="e11" fromLane="0" toLane="0" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e14r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e4r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e8" to="e17r" fromLane="0" toLane="0" shape="-0.31,-63.41 -0.78,-61.37 -0.91,-60.78 -1.25,-59.33 -1.67,-57.52 -1.89,-56.55 -2.22,-55.09 -2.43,-54.12 -2.76,-52.66 -2.97,-51.69 -3.18,-50.72 -3.39,-49.74 -3.60,-48.77 -3.91,-47.30 -4.09,-46.45 -4.29,-45.48 -4.48,-44.50 -4.67,-43.53 -4.86,-42.55 -5.04,-41.57 -5.22,-40.60 -5.48,-39.13 -5.64,-38.15 -5.80,-37.17 -6.03,-35.69 -6.11,-35.20 -6.26,-34.22" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e9r" to="e4r" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e19" fromLane="0" toLane="0" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e1" fromLane="0" toLane="0" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="e28" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_7" to="e16" fromLane="0" toLane="0" via=":ring7_0_0" dir="r" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e14r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e17r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_1" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_1" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e4r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_1" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e24r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring7_0" to="e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring7_1" to="ring7_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0"/>

</net>
