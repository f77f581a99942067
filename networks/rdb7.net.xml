<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T13:49:02.091429+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <opendrive-files value="/work/shared/reference/ogrit_maps/rdb7.xodr"/>
    </input>

    <output>
        <output-file value="rdb7.net.xml"/>
        <output.original-names value="true"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds.except-deadend value="true"/>
    </junctions>

    <formats>
        <opendrive.curve-resolution value="0.5"/>
        <opendrive.internal-shapes value="true"/>
    </formats>

    <report>
        <ignore-errors value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" rectangularLaneCut="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m  +vunits=m +no_defs "/>

    <type id="driving" priority="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.65"/>

    <edge id=":115_0" function="internal">
        <lane id=":115_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="29.82" width="4.63" shape="-29.53,12.11,0.14 -39.28,14.43,0.14 -40.25,14.66,0.14 -41.70,15.01,0.14 -47.07,16.34,0.14 -53.24,17.86,0.14 -53.70,17.97,0.14 -54.16,18.09,0.14 -54.62,18.22,0.14 -55.08,18.35,0.14 -55.53,18.49,0.14 -55.99,18.63,0.14 -56.45,18.77,0.14 -57.01,18.96,0.14 -58.43,19.42,0.14">
            <param key="origId" value="116_1"/>
        </lane>
    </edge>
    <edge id=":115_1" function="internal">
        <lane id=":115_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="30.33" width="3.72" shape="-59.78,15.33,0.14 -58.35,14.86,0.14 -57.78,14.67,0.14 -55.58,14.49,0.14 -53.61,15.67,0.14 -51.71,15.04,0.14 -50.29,14.56,0.14 -48.87,14.08,0.14 -47.92,13.75,0.14 -47.74,13.69,0.14 -46.50,13.26,0.14 -45.56,12.93,0.14 -44.62,12.60,0.14 -43.20,12.10,0.14 -37.71,10.15,0.14 -36.77,9.81,0.14 -35.35,9.32,0.14 -34.41,8.99,0.14 -32.52,8.34,0.14 -31.20,7.89,0.14">
            <param key="origId" value="123_-1"/>
        </lane>
    </edge>
    <edge id=":126_0" function="internal">
        <lane id=":126_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="37.94" width="3.50" shape="10.95,-73.15,0.14 10.78,-71.06,0.14 9.97,-67.17,0.14 8.36,-65.80,0.14 8.28,-64.80,0.14 8.21,-63.80,0.14 8.07,-61.80,0.14 7.97,-60.31,0.14 7.87,-58.81,0.14 7.75,-56.81,0.14 7.66,-55.31,0.14 7.64,-54.86,0.14 6.87,-40.83,0.14 6.82,-39.83,0.14 6.77,-38.83,0.14 6.72,-37.83,0.14 6.68,-36.83,0.14 6.65,-36.10,0.14">
            <param key="origId" value="127_-1"/>
        </lane>
    </edge>
    <edge id=":126_1" function="internal">
        <lane id=":126_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="37.75" width="3.50" shape="2.19,-36.07 2.41,-37.41 2.56,-38.40 2.64,-38.91 3.04,-41.30 3.36,-43.20,0.01 3.69,-45.10,0.02 4.01,-46.99,0.03 4.33,-48.89,0.04 4.66,-50.78,0.06 4.89,-52.12,0.08 5.05,-53.10,0.09 5.29,-54.58,0.10 5.38,-55.15,0.11 5.44,-55.55,0.11 5.59,-56.54,0.12 5.74,-57.52,0.12 5.88,-58.50,0.13 6.08,-59.98,0.14 6.21,-60.97,0.14 6.34,-61.95,0.14 6.52,-63.43,0.14 6.69,-64.91,0.14 6.79,-65.90,0.14 6.95,-67.38,0.14 7.04,-68.37,0.14 7.13,-69.36,0.14 7.26,-70.85,0.14 7.30,-71.34,0.14 7.46,-73.43,0.14">
            <param key="origId" value="134_1"/>
        </lane>
    </edge>
    <edge id=":137_0" function="internal">
        <lane id=":137_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.92" length="12.87" width="7.00" shape="24.04,-1.79,0.10 23.69,-1.60,0.09 23.34,-1.40,0.08 23.00,-1.18,0.07 22.67,-0.95,0.07 22.34,-0.72,0.06 22.03,-0.47,0.05 21.73,-0.21,0.04 21.45,0.06,0.04 21.17,0.33,0.03 20.90,0.62,0.03 20.64,0.91,0.02 20.40,1.21,0.02 20.17,1.52,0.01 19.94,1.83,0.01 19.73,2.15,0.01 19.53,2.47,0.01 19.34,2.80 19.16,3.13 19.00,3.47 18.84,3.81 17.31,6.98 17.02,7.53 16.72,8.04 16.55,8.34">
            <param key="origId" value="195_-2"/>
        </lane>
    </edge>
    <edge id=":137_1" function="internal">
        <lane id=":137_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.85" length="20.65" width="4.20" shape="8.55,-21.95 8.60,-21.02 8.63,-20.67 8.67,-20.30 8.73,-19.94 8.79,-19.58 8.87,-19.24 8.96,-18.89 9.06,-18.56 9.17,-18.23 9.29,-17.90 9.42,-17.58 9.57,-17.26 9.71,-16.98 9.87,-16.68 10.05,-16.38 10.23,-16.10 10.43,-15.82 10.64,-15.54 10.86,-15.28 11.09,-15.03 11.34,-14.78 11.59,-14.55 11.89,-14.30 12.20,-14.06 12.96,-13.49 13.11,-13.37 13.45,-13.13 13.77,-12.91 14.10,-12.70 14.43,-12.50 14.77,-12.30 15.12,-12.12 15.47,-11.95 15.83,-11.79,0.01 16.20,-11.64,0.01 16.57,-11.50,0.01 16.94,-11.37,0.02 17.32,-11.25,0.02 17.71,-11.14,0.02 18.10,-11.05,0.03 18.49,-10.97,0.03 18.89,-10.90,0.04 19.29,-10.85,0.05 19.70,-10.81,0.05 20.10,-10.78,0.06 20.51,-10.77,0.07 20.94,-10.77,0.08 21.56,-10.79,0.09 22.04,-10.81,0.10 22.52,-10.84,0.11 23.01,-10.87,0.12">
            <param key="origId" value="182_1"/>
        </lane>
    </edge>
    <edge id=":137_2" function="internal">
        <lane id=":137_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="33.40" width="7.00" shape="11.80,-21.53 11.97,-20.62 12.07,-20.40 12.18,-20.19 12.28,-20.00 12.38,-19.82 12.48,-19.65 12.58,-19.49 12.67,-19.33 12.76,-19.18 12.85,-19.03 12.93,-18.88 13.02,-18.73 13.09,-18.62 13.18,-18.47 13.26,-18.33 13.35,-18.20 13.44,-18.06 13.53,-17.93 13.63,-17.80 13.73,-17.67 13.83,-17.54 13.94,-17.41 13.48,-16.39 12.23,-14.03 12.70,-13.67 13.17,-13.28 13.63,-12.87 14.08,-12.44 14.51,-11.99 14.93,-11.53 15.32,-11.06 15.71,-10.57 16.07,-10.06 16.41,-9.55 16.74,-9.02 17.04,-8.48 17.33,-7.92 17.60,-7.36 17.84,-6.79 18.07,-6.21 18.26,-5.64 18.45,-5.04 18.61,-4.40 18.75,-3.79 18.86,-3.19 18.92,-2.77 19.00,-2.17 19.05,-1.55 19.08,-0.92 19.08,-0.30 19.06,0.33 19.02,0.96 18.96,1.58 18.87,2.20 18.76,2.82 18.62,3.43 18.46,4.04 18.28,4.65 18.07,5.24 17.84,5.83 17.59,6.40 17.33,6.94 17.17,7.25 16.89,7.77 16.62,8.22">
            <param key="origId" value="187_2"/>
        </lane>
    </edge>
    <edge id=":137_3" function="internal">
        <lane id=":137_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="17.13" width="5.04" shape="-10.69,-11.12 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.78,-14.64 -6.64,-14.74 -6.29,-14.96 -5.92,-15.19 -5.59,-15.42 -5.26,-15.65 -4.93,-15.90 -4.61,-16.15 -4.30,-16.41 -3.99,-16.68 -3.69,-16.95 -3.39,-17.24 -3.10,-17.53 -2.82,-17.83 -2.55,-18.13 -2.28,-18.45 -2.02,-18.77 -1.71,-19.19 -1.45,-19.56 -1.22,-19.90 -1.00,-20.26 -0.79,-20.62 -0.59,-20.99 -0.41,-21.37 -0.23,-21.75 -0.06,-22.14 0.10,-22.53 0.24,-22.93 0.38,-23.35 0.47,-23.65">
            <param key="origId" value="139_-2"/>
        </lane>
    </edge>
    <edge id=":137_4" function="internal">
        <lane id=":137_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="37.14" width="4.20" shape="-10.69,-11.12 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.77,-14.65 -6.60,-14.76 -6.21,-15.00 -5.67,-15.30 -5.13,-15.59 -4.57,-15.86 -4.00,-16.10 -3.42,-16.33 -2.84,-16.53 -2.24,-16.71 -1.64,-16.87 -1.04,-17.00 -0.43,-17.12 0.18,-17.21 0.80,-17.27 1.42,-17.32 2.01,-17.34 2.29,-17.34 2.67,-17.34 3.27,-17.31 3.89,-17.26 4.51,-17.19 5.12,-17.10 5.73,-16.98 6.33,-16.84 6.93,-16.68 7.52,-16.50 8.10,-16.29 8.68,-16.06 9.25,-15.81 9.80,-15.54 10.35,-15.25 10.89,-14.94 11.41,-14.61 11.90,-14.28 12.19,-14.06 14.81,-16.03 15.38,-16.30 15.59,-16.15 15.81,-16.00 16.02,-15.85 16.24,-15.71 16.47,-15.57 16.69,-15.43 16.93,-15.29,0.01 17.16,-15.16,0.01 17.40,-15.03,0.01 17.65,-14.91,0.01 17.90,-14.79,0.02 18.16,-14.68,0.02 18.42,-14.57,0.03 18.69,-14.47,0.03 18.96,-14.37,0.04 19.24,-14.29,0.04 19.52,-14.21,0.05 19.81,-14.14,0.06 20.10,-14.08,0.07 20.44,-14.03,0.07 20.57,-14.00,0.08 21.23,-13.97,0.09 21.69,-13.96,0.10 22.15,-13.94,0.11 22.58,-13.94,0.12">
            <param key="origId" value="147_-4"/>
        </lane>
    </edge>
    <edge id=":137_5" function="internal">
        <lane id=":137_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.49" length="38.09" width="7.00" shape="-10.69,-11.12 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.77,-14.65 -6.60,-14.76 -6.21,-15.00 -5.67,-15.30 -5.13,-15.59 -4.57,-15.86 -4.00,-16.10 -3.42,-16.33 -2.84,-16.53 -2.24,-16.71 -1.64,-16.87 -1.04,-17.00 -0.43,-17.12 0.18,-17.21 0.80,-17.27 1.42,-17.32 2.01,-17.34 2.29,-17.34 2.67,-17.34 3.27,-17.31 3.89,-17.26 4.51,-17.19 5.12,-17.10 5.73,-16.98 6.33,-16.84 6.93,-16.68 7.52,-16.50 8.10,-16.29 8.68,-16.06 9.25,-15.81 9.80,-15.54 10.35,-15.25 10.89,-14.94 11.41,-14.61 11.90,-14.28 12.22,-14.04 12.69,-13.68 13.17,-13.28 13.63,-12.87 14.08,-12.44 14.51,-12.00 14.92,-11.54 15.32,-11.06 15.70,-10.57 16.06,-10.07 16.41,-9.55 16.74,-9.02 17.04,-8.48 17.33,-7.93 17.59,-7.37 17.84,-6.80 18.06,-6.21 18.27,-5.62 18.45,-5.03 18.61,-4.42 18.74,-3.82 18.77,-3.65">
            <param key="origId" value="167_-4"/>
        </lane>
    </edge>
    <edge id=":137_6" function="internal">
        <lane id=":137_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.49" length="12.35" width="7.00" shape="18.77,-3.65 18.86,-3.20 18.95,-2.58 19.02,-1.96 19.06,-1.34 19.08,-0.71 19.08,-0.08 19.05,0.54 19.00,1.17 18.93,1.79 18.83,2.41 18.71,3.03 18.57,3.64 18.40,4.25 18.21,4.85 17.99,5.44 17.76,6.02 17.51,6.59 17.32,6.95 17.20,7.19 16.92,7.72 16.62,8.22">
            <param key="origId" value="167_-4"/>
        </lane>
    </edge>
    <edge id=":18#1_0" function="internal">
        <lane id=":18#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="4.60" width="4.17" shape="4.26,24.91,0.14 3.40,29.43,0.15"/>
    </edge>
    <edge id=":20.10_0" function="internal">
        <lane id=":20.10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.00" width="5.07" shape="8.04,-25.00,0.01 8.07,-24.12,0.01 8.27,-23.53,0.00 8.47,-22.93,0.00 8.47,-22.06"/>
    </edge>
    <edge id=":22.10_0" function="internal">
        <lane id=":22.10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.30" width="3.50" shape="8.49,-31.83,0.14 8.48,-31.54,0.14"/>
    </edge>
    <edge id=":23.0_0" function="internal">
        <lane id=":23.0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.44" width="7.00" shape="16.54,8.34 16.14,8.94 15.86,9.34 15.55,9.74 15.09,10.29"/>
    </edge>
    <edge id=":24.11_0" function="internal">
        <lane id=":24.11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.06" width="4.34" shape="1.21,-30.48 1.35,-31.37 1.52,-31.97 1.70,-32.57 1.86,-33.46"/>
    </edge>
    <edge id=":26.16_0" function="internal">
        <lane id=":26.16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.01" length="5.54" width="3.59" shape="-70.77,532.05,0.15 -71.91,533.33,0.15 -72.92,533.66,0.15 -73.79,533.06,0.15 -74.53,531.52,0.15"/>
    </edge>
    <edge id=":27.13_0" function="internal">
        <lane id=":27.13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="486.08,-136.25,0.14 487.57,-135.75,0.14 488.23,-135.02,0.14 488.04,-134.06,0.14 487.00,-132.87,0.14"/>
    </edge>
    <edge id=":27.17_0" function="internal">
        <lane id=":27.17_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="0.30" width="3.50" shape="82.52,-21.26,0.14 82.23,-21.18,0.14"/>
    </edge>
    <edge id=":27.17_1" function="internal">
        <lane id=":27.17_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="0.30" width="3.50" shape="81.26,-24.54,0.14 81.55,-24.62,0.14"/>
    </edge>
    <edge id=":28.14_0" function="internal">
        <lane id=":28.14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.21" length="5.94" width="3.50" shape="-72.42,24.38,0.14 -74.21,23.97,0.14 -75.04,23.20,0.14 -74.93,22.06,0.14 -73.86,20.57,0.14"/>
    </edge>
    <edge id=":3.21_0" function="internal">
        <lane id=":3.21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.30" width="4.00" shape="-3.64,26.06,0.15 -3.60,25.76,0.15"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="30.40" width="4.07" shape="60.47,-14.33,0.14 58.47,-13.68,0.14 50.39,-11.10,0.14 49.45,-10.80,0.14 48.50,-10.49,0.14 46.60,-9.87,0.14 45.66,-9.56,0.14 43.77,-8.93,0.14 42.36,-8.45,0.14 39.88,-7.61,0.14 39.40,-7.45,0.14 38.45,-7.13,0.14 37.96,-6.97,0.14 37.00,-6.66,0.14 36.04,-6.36,0.14 35.55,-6.21,0.14 34.59,-5.91,0.14 34.10,-5.76,0.14 33.52,-5.59,0.14 33.04,-5.44,0.14 32.58,-5.29,0.14 31.56,-4.96,0.14">
            <param key="origId" value="36_-1"/>
        </lane>
    </edge>
    <edge id=":30_1" function="internal">
        <lane id=":30_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="39.24" width="3.50" shape="29.26,-11.73,0.14 29.56,-13.95,0.14 30.01,-14.06,0.14 30.47,-14.17,0.14 31.93,-10.79,0.14 32.59,-10.46,0.14 33.08,-10.59,0.14 33.56,-10.72,0.14 34.05,-10.84,0.14 34.53,-10.95,0.14 35.02,-11.06,0.14 35.51,-11.17,0.14 36.00,-11.27,0.14 36.49,-11.37,0.14 36.98,-11.46,0.14 37.47,-11.55,0.14 37.97,-11.63,0.14 38.46,-11.70,0.14 38.96,-11.77,0.14 44.72,-12.58,0.14 45.21,-12.65,0.14 45.71,-12.72,0.14 46.20,-12.80,0.14 46.69,-12.88,0.14 47.19,-12.97,0.14 47.68,-13.05,0.14 48.17,-13.14,0.14 48.66,-13.24,0.14 49.15,-13.33,0.14 49.64,-13.43,0.14 50.13,-13.54,0.14 50.62,-13.64,0.14 51.11,-13.75,0.14 51.60,-13.86,0.14 52.08,-13.98,0.14 52.57,-14.10,0.14 53.05,-14.22,0.14 53.54,-14.34,0.14 54.02,-14.47,0.14 54.50,-14.60,0.14 54.99,-14.73,0.14 55.47,-14.87,0.14 55.95,-15.00,0.14 56.43,-15.15,0.14 56.91,-15.29,0.14 57.38,-15.44,0.14 56.60,-19.53,0.14 58.46,-20.62,0.14">
            <param key="origId" value="32_1"/>
        </lane>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="40.69" width="4.00" shape="3.38,29.57,0.15 3.18,30.58,0.15 3.02,31.56,0.15 2.94,32.05,0.15 2.83,32.73,0.15 2.67,33.73,0.15 2.50,34.72,0.15 2.33,35.72,0.15 2.15,36.72,0.15 1.96,37.71,0.15 1.77,38.71,0.15 0.01,47.57,0.15 -0.18,48.55,0.15 -0.47,50.02,0.15 -0.84,51.97,0.15 -1.03,52.95,0.15 -3.71,67.49,0.15 -4.09,69.56,0.15">
            <param key="origId" value="41_1"/>
        </lane>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="41.51" width="4.00" shape="-7.88,68.86,0.15 -7.50,66.80,0.15 -6.92,66.40,0.15 -5.26,66.19,0.15 -5.08,65.20,0.15 -4.92,64.22,0.15 -4.75,63.23,0.15 -4.60,62.24,0.15 -4.52,61.74,0.15 -4.37,60.75,0.15 -4.23,59.76,0.15 -4.09,58.77,0.15 -4.03,58.27,0.15 -3.90,57.28,0.15 -3.77,56.29,0.15 -3.65,55.29,0.15 -3.54,54.30,0.15 -3.43,53.30,0.15 -3.38,52.80,0.15 -3.28,51.81,0.15 -3.19,50.81,0.15 -3.10,49.81,0.15 -2.83,46.65,0.15 -2.75,45.65,0.15 -2.63,44.15,0.15 -2.55,43.16,0.15 -2.40,41.16,0.15 -2.26,39.16,0.15 -2.16,37.67,0.15 -2.03,35.67,0.15 -1.97,34.67,0.15 -1.78,31.45,0.15 -1.69,29.99,0.15 -1.65,29.36,0.15">
            <param key="origId" value="46_-1"/>
        </lane>
    </edge>
    <edge id=":4.25_0" function="internal">
        <lane id=":4.25_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.04" width="4.51" shape="-23.69,10.75,0.14 -26.65,11.44,0.14"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="16.04" width="4.22" shape="14.85,10.58 14.65,10.82 14.22,11.28 13.78,11.73 13.31,12.17 10.83,14.19 10.51,14.43 10.20,14.69 9.90,14.95 9.61,15.21 9.32,15.49 9.03,15.77,0.01 8.76,16.06,0.01 8.49,16.36,0.01 8.22,16.67,0.02 7.97,16.98,0.02 7.72,17.30,0.02 7.48,17.63,0.03 7.25,17.97,0.03 7.02,18.32,0.04 6.81,18.67,0.05 6.61,19.03,0.05 6.41,19.40,0.06 6.23,19.77,0.07 6.05,20.15,0.07 5.89,20.54,0.08 5.74,20.93,0.09 5.61,21.30,0.10 5.42,21.89,0.11 5.11,22.89,0.12">
            <param key="origId" value="51_-2"/>
        </lane>
    </edge>
    <edge id=":49_1" function="internal">
        <lane id=":49_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="36.87" width="4.50" shape="14.85,10.58 14.65,10.82 14.22,11.28 13.78,11.73 13.32,12.16 12.84,12.58 12.35,12.98 11.84,13.36 11.31,13.72 10.78,14.06 10.22,14.37 9.65,14.66 9.07,14.92 8.48,15.16 7.88,15.36 7.27,15.54 6.65,15.70 6.03,15.84 5.41,15.96 4.79,16.06 4.16,16.14 3.53,16.19 2.89,16.22 2.26,16.23 1.63,16.22 0.99,16.18 0.38,16.12 0.00,16.07 -0.29,16.03 -0.89,15.92 -1.50,15.79 -2.12,15.63 -2.72,15.45 -3.32,15.24 -3.91,15.02 -4.49,14.77 -5.06,14.50 -5.62,14.21 -6.17,13.90 -6.71,13.57 -7.24,13.22 -7.73,12.87 -9.74,14.66 -10.78,15.59 -10.95,15.46 -11.13,15.33 -11.31,15.19 -11.49,15.06 -11.67,14.93 -11.86,14.80 -12.06,14.67,0.01 -12.26,14.55,0.01 -12.46,14.42,0.01 -12.67,14.30,0.02 -12.88,14.18,0.02 -13.11,14.06,0.02 -13.34,13.95,0.03 -13.57,13.85,0.04 -13.81,13.75,0.04 -14.06,13.66,0.05 -14.32,13.58,0.06 -14.58,13.50,0.07 -14.88,13.44,0.08 -15.62,13.38,0.09 -16.08,13.35,0.10 -16.56,13.32,0.11 -17.03,13.29,0.12 -17.50,13.27,0.13 -17.99,13.26,0.13">
            <param key="origId" value="59_-4"/>
        </lane>
    </edge>
    <edge id=":49_2" function="internal">
        <lane id=":49_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.44" length="37.83" width="6.40" shape="14.85,10.58 14.65,10.82 14.22,11.28 13.78,11.73 13.32,12.16 12.84,12.58 12.35,12.98 11.84,13.36 11.31,13.72 10.78,14.06 10.22,14.37 9.65,14.66 9.07,14.92 8.48,15.16 7.88,15.36 7.27,15.54 6.65,15.70 6.03,15.84 5.41,15.96 4.79,16.06 4.16,16.14 3.53,16.19 2.89,16.22 2.26,16.23 1.63,16.22 0.99,16.18 0.38,16.12 0.00,16.07 -0.29,16.03 -0.89,15.92 -1.50,15.79 -2.12,15.63 -2.72,15.45 -3.32,15.24 -3.91,15.02 -4.49,14.77 -5.06,14.50 -5.62,14.21 -6.17,13.90 -6.71,13.57 -7.24,13.22 -7.76,12.85 -8.29,12.44 -8.78,12.03 -9.25,11.60 -9.70,11.16 -10.13,10.70 -10.55,10.23 -10.94,9.74 -11.32,9.23 -11.67,8.72 -12.01,8.18 -12.33,7.64 -12.62,7.09 -12.90,6.52 -13.15,5.94 -13.38,5.36 -13.58,4.77 -13.77,4.17 -13.93,3.56 -14.07,2.95 -14.19,2.34 -14.22,2.16">
            <param key="origId" value="79_-4"/>
        </lane>
    </edge>
    <edge id=":49_6" function="internal">
        <lane id=":49_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.44" length="12.17" width="6.40" shape="-14.22,2.16 -14.28,1.72 -14.35,1.10 -14.39,0.48 -14.42,-0.15 -14.42,-0.77 -14.40,-1.39 -14.35,-2.01 -14.28,-2.63 -14.19,-3.25 -14.08,-3.86 -13.94,-4.47 -13.78,-5.07 -13.60,-5.66 -13.40,-6.25 -13.18,-6.83 -12.94,-7.40 -12.67,-7.96 -12.39,-8.51 -12.09,-9.05 -11.81,-9.51">
            <param key="origId" value="79_-4"/>
        </lane>
    </edge>
    <edge id=":49_3" function="internal">
        <lane id=":49_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.02" length="13.34" width="6.40" shape="-19.71,0.89,0.12 -19.61,0.84,0.12 -19.19,0.59,0.11 -18.67,0.27,0.10 -18.31,0.03,0.09 -17.97,-0.21,0.08 -17.64,-0.46,0.08 -17.32,-0.72,0.07 -17.01,-1.00,0.06 -16.72,-1.28,0.05 -16.43,-1.57,0.04 -16.16,-1.87,0.04 -15.89,-2.18,0.03 -15.64,-2.50,0.03 -15.40,-2.82,0.02 -15.17,-3.15,0.02 -14.95,-3.48,0.01 -14.74,-3.82,0.01 -14.55,-4.16,0.01 -14.36,-4.51 -14.18,-4.87 -14.05,-5.16 -12.37,-8.54 -12.07,-9.07 -11.81,-9.51">
            <param key="origId" value="113_-2"/>
        </lane>
    </edge>
    <edge id=":49_4" function="internal">
        <lane id=":49_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.95" length="20.39" width="4.50" shape="-3.99,20.72,0.14 -4.02,20.55,0.14 -4.11,20.08,0.13 -4.21,19.60,0.13 -4.31,19.13,0.12 -4.41,18.66,0.10 -4.51,18.19,0.09 -4.61,17.71,0.08 -4.70,17.35,0.07 -4.80,17.03,0.06 -4.90,16.73,0.05 -5.01,16.43,0.04 -5.13,16.13,0.03 -5.26,15.84,0.03 -5.40,15.56,0.02 -5.54,15.28,0.02 -5.70,15.01,0.01 -5.87,14.74,0.01 -6.04,14.49 -6.23,14.24 -6.43,14.00 -6.65,13.77 -6.87,13.55 -7.13,13.32 -7.29,13.20 -7.80,12.82 -8.19,12.53 -8.51,12.29 -8.81,12.08 -9.12,11.87 -9.43,11.68 -9.76,11.49 -10.08,11.31 -10.42,11.14 -10.76,10.99,0.01 -11.10,10.84,0.01 -11.45,10.70,0.01 -11.81,10.57,0.02 -12.17,10.46,0.02 -12.54,10.36,0.02 -12.91,10.26,0.03 -13.29,10.19,0.04 -13.67,10.12,0.04 -14.06,10.07,0.05 -14.45,10.03,0.06 -14.84,10.01,0.07 -15.25,10.00,0.08 -16.02,10.02,0.09 -16.50,10.03,0.10 -16.99,10.05,0.11 -17.47,10.07,0.12 -17.96,10.10,0.13 -18.46,10.13,0.13">
            <param key="origId" value="95_-2"/>
        </lane>
    </edge>
    <edge id=":49_5" function="internal">
        <lane id=":49_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="31.39" width="6.40" shape="-3.99,20.72,0.14 -4.09,20.18,0.14 -4.19,19.71,0.13 -4.29,19.23,0.12 -4.39,18.76,0.11 -4.49,18.30,0.09 -4.61,17.70,0.08 -4.70,17.35,0.07 -4.80,17.03,0.06 -4.90,16.73,0.05 -5.01,16.43,0.04 -5.13,16.13,0.03 -5.26,15.84,0.03 -5.40,15.56,0.02 -5.54,15.28,0.02 -5.70,15.01,0.01 -5.87,14.74,0.01 -6.04,14.49 -6.23,14.24 -6.43,14.00 -6.65,13.77 -6.87,13.55 -7.13,13.32 -7.29,13.20 -7.82,12.80 -6.65,10.38 -5.95,8.77 -6.30,8.45 -6.64,8.12 -6.96,7.79 -7.28,7.43 -7.57,7.07 -7.86,6.70 -8.13,6.31 -8.38,5.92 -8.63,5.52 -8.85,5.11 -9.06,4.69 -9.26,4.26 -9.44,3.83 -9.60,3.39 -9.74,2.94 -9.87,2.49 -9.98,2.03 -10.08,1.57 -10.16,1.11 -10.22,0.64 -10.26,0.18 -10.28,-0.29 -10.29,-0.76 -10.28,-1.23 -10.26,-1.70 -10.21,-2.17 -10.15,-2.63 -10.07,-3.10 -9.97,-3.56 -9.86,-4.01 -9.73,-4.46 -9.58,-4.91 -9.42,-5.35 -9.24,-5.78 -9.04,-6.21 -8.83,-6.63 -8.60,-7.04 -8.35,-7.45">
            <param key="origId" value="98_-2"/>
        </lane>
    </edge>
    <edge id=":5#1_0" function="internal">
        <lane id=":5#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="4.18" width="4.16" shape="31.93,-5.07,0.14 27.97,-3.73,0.14"/>
    </edge>
    <edge id=":7.15_0" function="internal">
        <lane id=":7.15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.97" width="3.70" shape="-28.37,4.71,0.14 -25.56,3.76,0.14"/>
    </edge>
    <edge id=":8.29_0" function="internal">
        <lane id=":8.29_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="1.59" width="6.40" shape="-11.72,-9.65 -11.46,-10.05 -11.30,-10.34 -11.12,-10.61 -10.82,-10.97"/>
    </edge>
    <edge id=":9.begin_0" function="internal">
        <lane id=":9.begin_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="53.17,-662.40,0.14 54.14,-663.64,0.14 55.05,-664.00,0.14 55.88,-663.50,0.14 56.65,-662.12,0.14"/>
    </edge>

    <edge id="-0" from="137" to="23.0" priority="1" type="driving" shape="13.61,6.43 13.33,6.85 13.04,7.26">
        <lane id="-0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.14" width="7.00" shape="16.62,8.22 16.54,8.34" type="driving">
            <param key="origId" value="0_-4"/>
        </lane>
    </edge>
    <edge id="-10" from="22.10" to="20.10" priority="1" type="driving" shape="6.74,-31.75,0.14 6.72,-31.25,0.14 6.70,-30.75,0.14 6.68,-30.25,0.14 6.65,-29.75,0.14 6.62,-29.25,0.14 6.59,-28.76,0.13 6.56,-28.26,0.10 6.53,-27.76,0.08 6.49,-27.25,0.06 6.45,-26.76,0.04 6.41,-26.26,0.03 6.36,-25.76,0.02 6.31,-25.26,0.01 6.26,-24.77 6.20,-24.27 6.14,-23.77">
        <lane id="-10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="6.56" width="3.50" shape="8.48,-31.54,0.14 8.47,-31.18,0.14 8.45,-30.68,0.14 8.43,-30.16,0.14 8.40,-29.65,0.14 8.37,-29.14,0.14 8.34,-28.65,0.13 8.31,-28.16,0.10 8.28,-27.64,0.08 8.23,-27.11,0.06 8.19,-26.62,0.04 8.15,-26.10,0.03 8.10,-25.59,0.02 8.04,-25.00,0.01" type="driving">
            <param key="origId" value="10_-2"/>
        </lane>
    </edge>
    <edge id="-11" from="137" to="24.11" priority="1" type="driving" shape="2.93,-23.12 3.02,-23.61 3.10,-24.10 3.17,-24.60 3.20,-24.91 3.86,-31.72">
        <lane id="-11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="6.96" width="5.04" shape="0.45,-23.57 0.54,-24.04 0.61,-24.48 0.67,-24.91 0.69,-25.15 1.21,-30.48" type="driving">
            <param key="origId" value="11_-2"/>
        </lane>
    </edge>
    <edge id="-15" from="115" to="7.15" priority="1" type="driving" shape="-31.28,7.65,0.14 -30.34,7.33,0.14 -26.35,5.99,0.14">
        <lane id="-15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.71" width="3.72" shape="-31.88,5.89,0.14 -30.93,5.57,0.14 -28.37,4.71,0.14" type="driving">
            <param key="origId" value="15_-2"/>
        </lane>
    </edge>
    <edge id="-16" from="26.16" to="39" priority="1" type="driving" shape="-72.75,531.77,0.15 -10.12,94.71,0.15 -9.98,93.72,0.15 -9.08,87.20,0.15 -8.94,86.21,0.15 -8.79,85.22,0.15 -8.64,84.23,0.15 -8.49,83.24,0.15 -8.34,82.25,0.15 -8.19,81.26,0.15 -8.03,80.28,0.15 -7.86,79.29,0.15 -7.70,78.30,0.15 -7.53,77.32,0.15 -7.36,76.33,0.15 -7.18,75.35,0.15 -7.01,74.36,0.15 -6.06,69.20,0.15">
        <lane id="-16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.43" width="3.59" shape="-74.53,531.52,0.15 -11.90,94.46,0.15 -11.76,93.47,0.15 -10.86,86.95,0.15 -10.72,85.95,0.15 -10.56,84.95,0.15 -10.41,83.96,0.15 -10.26,82.97,0.15 -10.11,81.98,0.15 -9.96,80.98,0.15 -9.80,79.98,0.15 -9.63,78.99,0.15 -9.47,78.00,0.15 -9.30,77.01,0.15 -9.13,76.02,0.15 -8.95,75.04,0.15 -8.78,74.04,0.15 -7.82,68.88,0.15" type="driving">
            <param key="origId" value="16_-1"/>
        </lane>
    </edge>
    <edge id="-17" from="27.17" to="30" priority="1" type="driving" shape="81.89,-22.90,0.14 78.73,-21.99,0.14 77.77,-21.71,0.14 75.85,-21.14,0.14 74.89,-20.86,0.14 72.98,-20.28,0.14 66.23,-18.23,0.14 64.79,-17.78,0.14 63.84,-17.49,0.14 61.93,-16.89,0.14 59.86,-16.23,0.14">
        <lane id="-17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="22.82" width="3.50" shape="82.23,-21.18,0.14 79.22,-20.31,0.14 78.27,-20.03,0.14 76.35,-19.46,0.14 75.39,-19.18,0.14 73.49,-18.61,0.14 66.74,-16.56,0.14 65.31,-16.11,0.14 64.36,-15.82,0.14 62.46,-15.22,0.14 60.39,-14.56,0.14" type="driving">
            <param key="origId" value="17_-1"/>
        </lane>
    </edge>
    <edge id="-21" from="39" to="3.21" priority="1" type="driving" shape="-1.90,29.34,0.15 -1.84,28.39,0.15 -1.80,27.89,0.15 -1.76,27.39,0.15 -1.71,26.89,0.15 -1.63,26.11,0.15">
        <lane id="-21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.17" width="4.00" shape="-3.90,29.21,0.15 -3.84,28.25,0.15 -3.79,27.73,0.15 -3.75,27.21,0.15 -3.70,26.69,0.15 -3.64,26.06,0.15" type="driving">
            <param key="origId" value="21_-2"/>
        </lane>
    </edge>
    <edge id="-23" from="23.0" to="49" priority="1" type="driving" shape="13.04,7.26 12.73,7.66 12.41,8.04">
        <lane id="-23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.37" width="7.00" shape="15.09,10.29 14.85,10.58" type="driving">
            <param key="origId" value="23_-4"/>
        </lane>
    </edge>
    <edge id="-27" from="27.17" to="27.13" priority="1" type="driving" shape="81.89,-22.90,0.14 91.80,-25.76,0.14 92.76,-26.04,0.14 93.73,-26.31,0.14 113.78,-31.97,0.14 115.22,-32.37,0.14 116.19,-32.64,0.14 486.54,-134.56,0.14">
        <lane id="-27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.65" width="3.50" shape="81.55,-24.62,0.14 91.31,-27.44,0.14 92.28,-27.72,0.14 93.25,-27.99,0.14 113.31,-33.65,0.14 114.75,-34.06,0.14 115.72,-34.33,0.14 486.08,-136.25,0.14" type="driving">
            <param key="origId" value="27_-1"/>
        </lane>
    </edge>
    <edge id="-28" from="28.14" to="115" priority="1" type="driving" shape="-73.24,22.21,0.14 -71.84,21.68,0.14 -70.90,21.34,0.14 -69.96,20.99,0.14 -69.02,20.65,0.14 -67.61,20.14,0.14 -66.20,19.64,0.14 -65.26,19.30,0.14 -63.84,18.81,0.14 -62.89,18.48,0.14 -61.95,18.16,0.14 -61.00,17.84,0.14 -60.05,17.52,0.14 -59.15,17.22,0.14">
        <lane id="-28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="15.02" width="3.50" shape="-73.86,20.57,0.14 -72.45,20.04,0.14 -71.50,19.70,0.14 -70.56,19.35,0.14 -69.62,19.00,0.14 -68.20,18.49,0.14 -66.79,17.99,0.14 -65.84,17.65,0.14 -64.41,17.16,0.14 -63.46,16.83,0.14 -62.51,16.50,0.14 -61.56,16.18,0.14 -60.61,15.86,0.14 -59.70,15.56,0.14" type="driving">
            <param key="origId" value="28_-1"/>
        </lane>
    </edge>
    <edge id="-29" from="8.29" to="137" priority="1" type="driving" shape="-8.46,-8.74 -8.16,-9.13 -7.83,-9.52 -7.50,-9.89 -7.15,-10.25 -6.79,-10.60 -6.58,-10.78">
        <lane id="-29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="6.40" shape="-10.82,-10.97 -10.69,-11.12" type="driving">
            <param key="origId" value="29_-4"/>
        </lane>
    </edge>
    <edge id="-3" from="3.21" to="49" priority="1" type="driving" shape="-1.63,26.11,0.15 -1.58,25.61,0.15 -1.53,25.11,0.15 -1.49,24.62,0.15 -1.46,24.12,0.15 -1.42,23.62,0.15 -1.40,23.12,0.15 -1.37,22.62,0.15 -1.36,22.17,0.15">
        <lane id="-3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="5.04" width="4.00" shape="-3.60,25.76,0.15 -3.57,25.41,0.15 -3.52,24.93,0.15 -3.49,24.48,0.15 -3.46,23.98,0.15 -3.42,23.50,0.15 -3.40,23.02,0.15 -3.37,22.54,0.15 -3.33,20.73,0.15" type="driving">
            <param key="origId" value="3_-2"/>
        </lane>
    </edge>
    <edge id="-5#0" from="30" to="5#1" priority="1" type="driving" shape="30.94,-6.89,0.14 29.78,-6.52,0.14">
        <lane id="-5#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.07" shape="32.12,-5.13,0.14 31.93,-5.07,0.14" type="driving">
            <param key="origId" value="5_-1"/>
        </lane>
    </edge>
    <edge id="-5#1" from="5#1" to="137" priority="1" type="driving" shape="29.41,-6.19,0.14 29.23,-6.34,0.14 28.56,-6.12,0.14 27.61,-5.81,0.14 26.66,-5.48,0.14 26.19,-5.32,0.14 25.25,-4.99,0.13 24.58,-4.75,0.12">
        <lane id="-5#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="4.35" width="4.16" shape="27.97,-3.73,0.14 27.34,-3.52,0.14 26.87,-3.36,0.14 25.94,-3.03,0.13 23.86,-2.29,0.10" type="driving">
            <param key="origId" value="5_-2"/>
        </lane>
    </edge>
    <edge id="-7" from="7.15" to="49" priority="1" type="driving" shape="-26.35,5.99,0.14 -25.62,5.74,0.14 -25.15,5.58,0.14 -24.68,5.41,0.14 -24.21,5.24,0.14 -23.74,5.06,0.14 -23.27,4.88,0.14 -22.81,4.70,0.14 -22.34,4.52,0.14 -21.88,4.33,0.14 -21.42,4.14,0.14 -20.96,3.94,0.14 -20.50,3.75,0.14 -20.04,3.54,0.14">
        <lane id="-7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="6.52" width="3.70" shape="-25.56,3.76,0.14 -25.31,3.67,0.14 -24.86,3.51,0.14 -24.40,3.33,0.14 -23.94,3.15,0.14 -23.48,2.97,0.14 -23.02,2.80,0.14 -22.59,2.62,0.14 -22.14,2.44,0.14 -21.68,2.24,0.14 -21.24,2.05,0.14 -19.53,1.27,0.14" type="driving">
            <param key="origId" value="7_-2"/>
        </lane>
    </edge>
    <edge id="-8" from="49" to="8.29" priority="1" type="driving" shape="-9.03,-7.91 -8.75,-8.33 -8.46,-8.74">
        <lane id="-8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.17" width="6.40" shape="-11.81,-9.51 -11.72,-9.65" type="driving">
            <param key="origId" value="8_-4"/>
        </lane>
    </edge>
    <edge id="-9" from="9.begin" to="126" priority="1" type="driving" shape="54.91,-662.26,0.14 9.88,-81.78,0.14 9.32,-74.65,0.14 9.21,-73.29,0.14">
        <lane id="-9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.75" width="3.50" shape="56.65,-662.12,0.14 11.62,-81.64,0.14 11.06,-74.51,0.14 10.95,-73.15,0.14" type="driving">
            <param key="origId" value="9_-1"/>
        </lane>
    </edge>
    <edge id="12" from="137" to="30" priority="1" type="driving" shape="23.34,-8.44,0.12 23.67,-8.49,0.12 24.17,-8.56,0.13 24.66,-8.64,0.13 25.15,-8.72,0.14 25.65,-8.81,0.14 26.14,-8.90,0.14 26.63,-8.99,0.14 27.12,-9.09,0.14 27.61,-9.19,0.14 28.10,-9.30,0.14 28.59,-9.41,0.14 29.07,-9.52,0.14 29.56,-9.64,0.14 30.04,-9.76,0.14">
        <lane id="12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="6.35" width="4.20" shape="23.02,-10.52,0.12 23.37,-10.57,0.12 23.86,-10.64,0.13 24.32,-10.71,0.13 24.79,-10.79,0.14 25.27,-10.88,0.14 25.76,-10.97,0.14 26.23,-11.05,0.14 26.70,-11.15,0.14 27.17,-11.25,0.14 27.64,-11.35,0.14 28.13,-11.46,0.14 28.59,-11.57,0.14 29.06,-11.68,0.14 29.26,-11.73,0.14" type="driving">
            <param key="origId" value="12_1"/>
        </lane>
    </edge>
    <edge id="16" from="39" to="26.16" priority="1" type="driving" shape="-6.06,69.20,0.15 -7.01,74.36,0.15 -7.18,75.35,0.15 -7.36,76.33,0.15 -7.53,77.32,0.15 -7.70,78.30,0.15 -7.86,79.29,0.15 -8.03,80.28,0.15 -8.19,81.26,0.15 -8.34,82.25,0.15 -8.49,83.24,0.15 -8.64,84.23,0.15 -8.79,85.22,0.15 -8.94,86.21,0.15 -9.08,87.20,0.15 -9.98,93.72,0.15 -10.12,94.71,0.15 -72.75,531.77,0.15">
        <lane id="16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.28" width="4.00" shape="-4.09,69.56,0.15 -5.04,74.72,0.15 -5.21,75.70,0.15 -5.39,76.68,0.15 -5.56,77.66,0.15 -5.73,78.63,0.15 -5.89,79.62,0.15 -6.06,80.61,0.15 -6.21,81.57,0.15 -6.36,82.55,0.15 -6.51,83.54,0.15 -6.66,84.53,0.15 -6.81,85.52,0.15 -6.96,86.50,0.15 -7.10,87.47,0.15 -8.00,93.99,0.15 -8.14,94.99,0.15 -70.77,532.05,0.15" type="driving">
            <param key="origId" value="16_1"/>
        </lane>
    </edge>
    <edge id="17" from="30" to="27.17" priority="1" type="driving" shape="59.86,-16.23,0.14 61.93,-16.89,0.14 63.84,-17.49,0.14 64.79,-17.78,0.14 66.23,-18.23,0.14 72.98,-20.28,0.14 74.89,-20.86,0.14 75.85,-21.14,0.14 77.77,-21.71,0.14 78.73,-21.99,0.14 81.89,-22.90,0.14">
        <lane id="17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="22.92" width="3.50" shape="59.33,-17.90,0.14 61.40,-18.56,0.14 63.32,-19.16,0.14 64.27,-19.45,0.14 65.72,-19.90,0.14 72.47,-21.95,0.14 74.39,-22.54,0.14 75.35,-22.82,0.14 77.27,-23.39,0.14 78.24,-23.67,0.14 81.26,-24.54,0.14" type="driving">
            <param key="origId" value="17_1"/>
        </lane>
    </edge>
    <edge id="18#0" from="18#1" to="39" priority="1" type="driving" shape="1.37,28.95,0.15 1.24,29.66,0.15">
        <lane id="18#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.14" width="4.17" shape="3.40,29.43,0.15 3.38,29.57,0.15" type="driving">
            <param key="origId" value="18_1"/>
        </lane>
    </edge>
    <edge id="18#1" from="49" to="18#1" priority="1" type="driving" shape="2.63,22.37,0.12 2.44,23.27,0.13 2.24,24.25,0.14 2.14,24.74,0.14 1.95,25.72,0.15 1.77,26.70,0.15 1.59,27.69,0.15 1.52,28.03,0.15 1.82,28.74,0.15">
        <lane id="18#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.15" width="4.22" shape="4.69,22.81,0.12 4.51,23.70,0.13 4.31,24.67,0.14 4.26,24.91,0.14" type="driving">
            <param key="origId" value="18_2"/>
        </lane>
    </edge>
    <edge id="20" from="20.10" to="137" priority="1" type="driving" shape="6.14,-23.76 6.01,-22.77">
        <lane id="20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.10" width="5.07" shape="8.47,-22.06 8.46,-21.96" type="driving">
            <param key="origId" value="20_2"/>
        </lane>
    </edge>
    <edge id="22" from="126" to="22.10" priority="1" type="driving" shape="6.90,-36.09,0.14 6.79,-33.19,0.14 6.74,-31.75,0.14">
        <lane id="22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="4.19" width="3.50" shape="8.65,-36.02,0.14 8.54,-33.13,0.14 8.49,-31.83,0.14" type="driving">
            <param key="origId" value="22_2"/>
        </lane>
    </edge>
    <edge id="24" from="24.11" to="126" priority="1" type="driving" shape="3.86,-31.72 3.94,-32.48 3.99,-32.98 4.05,-33.47 4.11,-33.97 4.28,-35.29 4.41,-36.28">
        <lane id="24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.62" width="4.34" shape="1.86,-33.46 1.89,-33.73 1.96,-34.24 2.13,-35.57 2.19,-36.07" type="driving">
            <param key="origId" value="24_1"/>
        </lane>
    </edge>
    <edge id="25" from="49" to="4.25" priority="1" type="driving" shape="-18.92,7.59,0.13 -19.32,7.66,0.14 -19.82,7.73,0.14 -20.31,7.82,0.14 -20.80,7.90,0.14 -21.29,7.99,0.14 -21.79,8.08,0.14 -22.28,8.17,0.14 -22.77,8.27,0.14 -23.26,8.36,0.14 -23.75,8.47,0.14 -24.24,8.57,0.14 -24.73,8.68,0.14 -25.21,8.79,0.14 -25.70,8.90,0.14">
        <lane id="25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="5.27" width="4.50" shape="-18.51,9.80,0.13 -18.97,9.88,0.14 -19.46,9.95,0.14 -19.93,10.04,0.14 -20.42,10.12,0.14 -20.89,10.20,0.14 -21.39,10.29,0.14 -21.85,10.38,0.14 -22.34,10.48,0.14 -22.81,10.56,0.14 -23.28,10.67,0.14 -23.69,10.75,0.14" type="driving">
            <param key="origId" value="25_2"/>
        </lane>
    </edge>
    <edge id="27" from="27.13" to="27.17" priority="1" type="driving" shape="486.54,-134.56,0.14 116.19,-32.64,0.14 115.22,-32.37,0.14 113.78,-31.97,0.14 93.73,-26.31,0.14 92.76,-26.04,0.14 91.80,-25.76,0.14 81.89,-22.90,0.14">
        <lane id="27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.60" width="3.50" shape="487.00,-132.87,0.14 116.65,-30.95,0.14 115.69,-30.68,0.14 114.25,-30.29,0.14 94.21,-24.63,0.14 93.24,-24.36,0.14 92.29,-24.08,0.14 82.52,-21.26,0.14" type="driving">
            <param key="origId" value="27_1"/>
        </lane>
    </edge>
    <edge id="28" from="115" to="28.14" priority="1" type="driving" shape="-59.15,17.22,0.14 -60.05,17.52,0.14 -61.00,17.84,0.14 -61.95,18.16,0.14 -62.89,18.48,0.14 -63.84,18.81,0.14 -65.26,19.30,0.14 -66.20,19.64,0.14 -67.61,20.14,0.14 -69.02,20.65,0.14 -69.96,20.99,0.14 -70.90,21.34,0.14 -71.84,21.68,0.14 -73.24,22.21,0.14">
        <lane id="28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="14.86" width="4.63" shape="-58.42,19.42,0.14 -59.31,19.72,0.14 -60.26,20.04,0.14 -61.21,20.36,0.14 -62.14,20.67,0.14 -63.08,21.00,0.14 -64.49,21.49,0.14 -65.42,21.82,0.14 -66.83,22.32,0.14 -68.23,22.83,0.14 -69.16,23.17,0.14 -70.10,23.52,0.14 -71.03,23.85,0.14 -72.42,24.38,0.14" type="driving">
            <param key="origId" value="28_1"/>
        </lane>
    </edge>
    <edge id="4" from="4.25" to="115" priority="1" type="driving" shape="-25.70,8.90,0.14 -30.57,10.04,0.14">
        <lane id="4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.95" width="4.51" shape="-26.65,11.44,0.14 -29.53,12.11,0.14" type="driving">
            <param key="origId" value="4_1"/>
        </lane>
    </edge>
    <edge id="9" from="126" to="9.begin" priority="1" type="driving" shape="9.21,-73.29,0.14 9.32,-74.65,0.14 9.88,-81.78,0.14 54.91,-662.26,0.14">
        <lane id="9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.73" width="3.50" shape="7.47,-73.43,0.14 7.58,-74.79,0.14 8.14,-81.92,0.14 53.17,-662.40,0.14" type="driving">
            <param key="origId" value="9_1"/>
        </lane>
    </edge>

    <junction id="115" type="priority" x="-44.86" y="12.44" z="0.14" incLanes="4_0 -28_0" intLanes=":115_0_0 :115_1_0" shape="-29.01,14.31,0.14 -32.48,4.13,0.14 -60.26,13.90,0.14 -57.68,21.62,0.14 -51.69,19.69,0.14 -47.21,18.39,0.14 -43.49,17.47,0.14 -39.73,16.66,0.14 -35.16,15.69,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="126" type="priority" x="6.81" y="-54.69" z="0.07" incLanes="-9_0 24_0" intLanes=":126_0_0 :126_1_0" shape="12.70,-73.01,0.07 5.72,-73.57,0.07 0.04,-36.35,0.07 10.40,-35.96,0.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="137" type="priority" x="9.00" y="-8.34" z="0.06" incLanes="-5#1_0 20_0 -29_0" intLanes=":137_0_0 :137_1_0 :137_2_0 :137_3_0 :137_4_0 :137_6_0" shape="24.57,-0.33,0.06 22.71,-12.60,0.06 18.72,-12.29,0.06 15.54,-12.71,0.06 13.18,-13.86,0.06 11.63,-15.73,0.06 10.90,-18.32,0.06 10.97,-21.64,0.06 -2.03,-24.03,0.06 -14.01,-12.03,0.06 19.43,10.31,0.06 20.56,7.96,0.06 20.98,5.81,0.06 21.14,3.90,0.06 21.49,2.22,0.06 22.48,0.81,0.06">
        <request index="0" response="000000" foes="100100" cont="0"/>
        <request index="1" response="010000" foes="010000" cont="0"/>
        <request index="2" response="010001" foes="110001" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="18#1" type="priority" x="1.37" y="28.95" z="0.15" incLanes="18#1_0" intLanes=":18#1_0_0" shape="6.33,25.34,0.15 1.85,26.24,0.15 1.33,29.19,0.15 5.43,29.94,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="20.10" type="priority" x="6.14" y="-23.77" incLanes="-10_0" intLanes=":20.10_0_0" shape="9.78,-24.82 6.31,-25.24 5.95,-22.29 10.97,-21.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="22.10" type="priority" x="6.74" y="-31.75" z="0.14" incLanes="22_0" intLanes=":22.10_0_0" shape="10.24,-31.77,0.14 6.75,-31.89,0.14 6.73,-31.61,0.14 10.23,-31.47,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="23.0" type="priority" x="13.04" y="7.26" incLanes="-0_0" intLanes=":23.0_0_0" shape="19.53,10.16 13.81,6.13 12.17,8.32 17.70,12.62">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="24.11" type="priority" x="3.86" y="-31.72" incLanes="-11_0" intLanes=":24.11_0_0" shape="4.02,-33.20 -0.30,-33.65 -0.61,-32.55 -0.82,-32.19 -1.02,-31.83 -1.19,-31.37 -1.30,-30.72 3.72,-30.24">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26.16" type="priority" x="-72.75" y="531.77" z="0.15" incLanes="16_0" intLanes=":26.16_0_0" shape="-72.75,531.77,0.15 -68.79,532.34,0.15 -72.75,531.77,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27.13" type="priority" x="486.54" y="-134.56" z="0.14" incLanes="-27_0" intLanes=":27.13_0_0" shape="486.54,-134.56,0.14 485.61,-137.93,0.14 486.54,-134.56,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27.17" type="priority" x="81.89" y="-22.90" z="0.14" incLanes="27_0 17_0" intLanes=":27.17_0_0 :27.17_1_0" shape="83.00,-19.58,0.14 81.06,-26.30,0.14 80.78,-26.22,0.14 82.71,-19.50,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="28.14" type="priority" x="-73.24" y="22.21" z="0.14" incLanes="28_0" intLanes=":28.14_0_0" shape="-73.24,22.21,0.14 -71.60,26.54,0.14 -73.24,22.21,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3.21" type="priority" x="-1.63" y="26.11" z="0.15" incLanes="-21_0" intLanes=":3.21_0_0" shape="-1.61,25.96,0.15 -5.59,25.56,0.15 -5.62,25.85,0.15 -1.65,26.26,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="30" type="priority" x="45.00" y="-11.57" z="0.14" incLanes="-17_0 12_0" intLanes=":30_0_0 :30_1_0" shape="60.92,-12.90,0.14 58.80,-19.56,0.14 52.54,-17.78,0.14 47.83,-16.82,0.14 43.87,-16.32,0.14 39.89,-15.89,0.14 35.11,-15.17,0.14 28.75,-13.77,0.14 32.18,-3.02,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="39" type="priority" x="-2.42" y="49.27" z="0.15" incLanes="18#0_0 -16_0" intLanes=":39_0_0 :39_1_0" shape="5.46,29.81,0.15 -5.89,29.09,0.15 -6.35,37.52,0.15 -6.61,43.78,0.15 -6.86,48.93,0.15 -7.31,54.05,0.15 -8.16,60.23,0.15 -9.59,68.55,0.15 -2.13,69.92,0.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4.25" type="priority" x="-25.70" y="8.90" z="0.14" incLanes="25_0" intLanes=":4.25_0_0" shape="-23.24,12.96,0.14 -24.23,8.57,0.14 -27.17,9.24,0.14 -26.14,13.63,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="49" type="priority" x="-3.79" y="7.21" z="0.07" incLanes="-23_0 -7_0 -3_0" intLanes=":49_0_0 :49_1_0 :49_6_0 :49_3_0 :49_4_0 :49_5_0" shape="19.09,10.88,0.07 -14.36,-11.46,0.07 -15.61,-9.01,0.07 -16.18,-6.86,0.07 -16.50,-4.96,0.07 -17.00,-3.28,0.07 -18.12,-1.77,0.07 -20.30,-0.41,0.07 -18.15,12.02,0.07 -14.17,11.64,0.07 -10.93,11.98,0.07 -8.43,13.06,0.07 -6.66,14.87,0.07 -5.63,17.41,0.07 -5.33,20.69,0.07 6.76,23.24,0.07">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="101000" foes="101000" cont="1"/>
        <request index="3" response="000000" foes="100100" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001110" cont="0"/>
    </junction>
    <junction id="5#1" type="priority" x="29.78" y="-6.52" z="0.14" incLanes="-5#0_0" intLanes=":5#1_0_0" shape="33.11,-3.31,0.14 31.87,-7.19,0.14 27.29,-5.70,0.14 27.66,-1.43,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7.15" type="priority" x="-26.35" y="5.99" z="0.14" incLanes="-15_0" intLanes=":7.15_0_0" shape="-24.93,5.50,0.14 -26.13,2.00,0.14 -28.96,2.94,0.14 -27.78,6.47,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8.29" type="priority" x="-8.46" y="-8.74" incLanes="-8_0" intLanes=":8.29_0_0" shape="-7.57,-9.81 -12.65,-13.73 -14.48,-11.29 -9.24,-7.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9.begin" type="priority" x="54.91" y="-662.26" z="0.14" incLanes="9_0" intLanes=":9.begin_0_0" shape="54.91,-662.26,0.14 51.42,-662.53,0.14 54.91,-662.26,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":137_6_0" type="internal" x="18.77" y="-3.65" incLanes=":137_5_0 -5#1_0 20_0" intLanes=":137_0_0 :137_2_0"/>
    <junction id=":49_6_0" type="internal" x="-14.22" y="2.16" incLanes=":49_2_0 -3_0 -7_0" intLanes=":49_3_0 :49_5_0"/>

    <connection from="-0" to="-23" fromLane="0" toLane="0" via=":23.0_0_0" dir="s" state="M"/>
    <connection from="-10" to="20" fromLane="0" toLane="0" via=":20.10_0_0" dir="s" state="M"/>
    <connection from="-11" to="24" fromLane="0" toLane="0" via=":24.11_0_0" dir="s" state="M"/>
    <connection from="-15" to="-7" fromLane="0" toLane="0" via=":7.15_0_0" dir="s" state="M"/>
    <connection from="-16" to="-21" fromLane="0" toLane="0" shape="-7.88,68.86,0.15 -7.50,66.80,0.15 -6.92,66.40,0.15 -5.26,66.19,0.15 -5.08,65.20,0.15 -4.92,64.22,0.15 -4.75,63.23,0.15 -4.60,62.24,0.15 -4.52,61.74,0.15 -4.37,60.75,0.15 -4.23,59.76,0.15 -4.09,58.77,0.15 -4.03,58.27,0.15 -3.90,57.28,0.15 -3.77,56.29,0.15 -3.65,55.29,0.15 -3.54,54.30,0.15 -3.43,53.30,0.15 -3.38,52.80,0.15 -3.28,51.81,0.15 -3.19,50.81,0.15 -3.10,49.81,0.15 -2.83,46.65,0.15 -2.75,45.65,0.15 -2.63,44.15,0.15 -2.55,43.16,0.15 -2.40,41.16,0.15 -2.26,39.16,0.15 -2.16,37.67,0.15 -2.03,35.67,0.15 -1.97,34.67,0.15 -1.78,31.45,0.15 -1.69,29.99,0.15 -1.65,29.36,0.15" via=":39_1_0" dir="s" state="M">
        <param key="origId" value="46_-1"/>
    </connection>
    <connection from="-17" to="-5#0" fromLane="0" toLane="0" shape="60.47,-14.33,0.14 58.47,-13.68,0.14 50.39,-11.10,0.14 49.45,-10.80,0.14 48.50,-10.49,0.14 46.60,-9.87,0.14 45.66,-9.56,0.14 43.77,-8.93,0.14 42.36,-8.45,0.14 39.88,-7.61,0.14 39.40,-7.45,0.14 38.45,-7.13,0.14 37.96,-6.97,0.14 37.00,-6.66,0.14 36.04,-6.36,0.14 35.55,-6.21,0.14 34.59,-5.91,0.14 34.10,-5.76,0.14 33.52,-5.59,0.14 33.04,-5.44,0.14 32.58,-5.29,0.14 31.63,-4.98,0.14" via=":30_0_0" dir="s" state="M">
        <param key="origId" value="36_-1"/>
    </connection>
    <connection from="-21" to="-3" fromLane="0" toLane="0" via=":3.21_0_0" dir="s" state="M"/>
    <connection from="-23" to="18#1" fromLane="0" toLane="0" shape="15.02,10.39 14.65,10.82 14.22,11.28 13.78,11.73 13.31,12.17 10.83,14.19 10.51,14.43 10.20,14.69 9.90,14.95 9.61,15.21 9.32,15.49 9.03,15.77,0.01 8.76,16.06,0.01 8.49,16.36,0.01 8.22,16.67,0.02 7.97,16.98,0.02 7.72,17.30,0.02 7.48,17.63,0.03 7.25,17.97,0.03 7.02,18.32,0.04 6.81,18.67,0.05 6.61,19.03,0.05 6.41,19.40,0.06 6.23,19.77,0.07 6.05,20.15,0.07 5.89,20.54,0.08 5.74,20.93,0.09 5.61,21.30,0.10 5.42,21.89,0.11 5.13,22.84,0.12" via=":49_0_0" dir="s" state="M">
        <param key="origId" value="51_-2"/>
    </connection>
    <connection from="-23" to="25" fromLane="0" toLane="0" shape="15.02,10.39 14.65,10.82 14.22,11.28 13.78,11.73 13.32,12.16 12.84,12.58 12.35,12.98 11.84,13.36 11.31,13.72 10.78,14.06 10.22,14.37 9.65,14.66 9.07,14.92 8.48,15.16 7.88,15.36 7.27,15.54 6.65,15.70 6.03,15.84 5.41,15.96 4.79,16.06 4.16,16.14 3.53,16.19 2.89,16.22 2.26,16.23 1.63,16.22 0.99,16.18 0.38,16.12 0.00,16.07 -0.29,16.03 -0.89,15.92 -1.50,15.79 -2.12,15.63 -2.72,15.45 -3.32,15.24 -3.91,15.02 -4.49,14.77 -5.06,14.50 -5.62,14.21 -6.17,13.90 -6.71,13.57 -7.24,13.22 -7.73,12.87 -9.74,14.66 -10.78,15.59 -10.95,15.46 -11.13,15.33 -11.31,15.19 -11.49,15.06 -11.67,14.93 -11.86,14.80 -12.06,14.67,0.01 -12.26,14.55,0.01 -12.46,14.42,0.01 -12.67,14.30,0.02 -12.88,14.18,0.02 -13.11,14.06,0.02 -13.34,13.95,0.03 -13.57,13.85,0.04 -13.81,13.75,0.04 -14.06,13.66,0.05 -14.32,13.58,0.06 -14.58,13.50,0.07 -14.88,13.44,0.08 -15.62,13.38,0.09 -16.08,13.35,0.10 -16.56,13.32,0.11 -17.03,13.29,0.12 -17.50,13.27,0.13 -17.99,13.26,0.13" via=":49_1_0" dir="L" state="M">
        <param key="origId" value="59_-4"/>
    </connection>
    <connection from="-23" to="-8" fromLane="0" toLane="0" shape="15.02,10.39 14.65,10.82 14.22,11.28 13.78,11.73 13.32,12.16 12.84,12.58 12.35,12.98 11.84,13.36 11.31,13.72 10.78,14.06 10.22,14.37 9.65,14.66 9.07,14.92 8.48,15.16 7.88,15.36 7.27,15.54 6.65,15.70 6.03,15.84 5.41,15.96 4.79,16.06 4.16,16.14 3.53,16.19 2.89,16.22 2.26,16.23 1.63,16.22 0.99,16.18 0.38,16.12 0.00,16.07 -0.29,16.03 -0.89,15.92 -1.50,15.79 -2.12,15.63 -2.72,15.45 -3.32,15.24 -3.91,15.02 -4.49,14.77 -5.06,14.50 -5.62,14.21 -6.17,13.90 -6.71,13.57 -7.24,13.22 -7.76,12.85 -8.29,12.44 -8.78,12.03 -9.25,11.60 -9.70,11.16 -10.13,10.70 -10.55,10.23 -10.94,9.74 -11.32,9.23 -11.67,8.72 -12.01,8.18 -12.33,7.64 -12.62,7.09 -12.90,6.52 -13.15,5.94 -13.38,5.36 -13.58,4.77 -13.77,4.17 -13.93,3.56 -14.07,2.95 -14.19,2.34 -14.28,1.72 -14.35,1.10 -14.39,0.48 -14.42,-0.15 -14.42,-0.77 -14.40,-1.39 -14.35,-2.01 -14.28,-2.63 -14.19,-3.25 -14.08,-3.86 -13.94,-4.47 -13.78,-5.07 -13.60,-5.66 -13.40,-6.25 -13.18,-6.83 -12.94,-7.40 -12.67,-7.96 -12.39,-8.51 -12.09,-9.05 -11.79,-9.53" via=":49_2_0" dir="t" state="m">
        <param key="origId" value="79_-4"/>
    </connection>
    <connection from="-27" to="27" fromLane="0" toLane="0" via=":27.13_0_0" dir="t" state="M"/>
    <connection from="-28" to="-15" fromLane="0" toLane="0" shape="-59.78,15.33,0.14 -58.35,14.86,0.14 -57.78,14.67,0.14 -55.58,14.49,0.14 -53.61,15.67,0.14 -51.71,15.04,0.14 -50.29,14.56,0.14 -48.87,14.08,0.14 -47.92,13.75,0.14 -47.74,13.69,0.14 -46.50,13.26,0.14 -45.56,12.93,0.14 -44.62,12.60,0.14 -43.20,12.10,0.14 -37.71,10.15,0.14 -36.77,9.81,0.14 -35.35,9.32,0.14 -34.41,8.99,0.14 -32.52,8.34,0.14 -31.20,7.89,0.14" via=":115_1_0" dir="s" state="M">
        <param key="origId" value="123_-1"/>
    </connection>
    <connection from="-29" to="-11" fromLane="0" toLane="0" shape="-8.66,-13.21 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.78,-14.64 -6.64,-14.74 -6.29,-14.96 -5.92,-15.19 -5.59,-15.42 -5.26,-15.65 -4.93,-15.90 -4.61,-16.15 -4.30,-16.41 -3.99,-16.68 -3.69,-16.95 -3.39,-17.24 -3.10,-17.53 -2.82,-17.83 -2.55,-18.13 -2.28,-18.45 -2.02,-18.77 -1.76,-19.13 -1.71,-19.19 -1.45,-19.56 -1.22,-19.90 -1.00,-20.26 -0.79,-20.62 -0.59,-20.99 -0.41,-21.37 -0.23,-21.75 -0.06,-22.14 0.10,-22.53 0.24,-22.93 0.38,-23.35 0.47,-23.65" via=":137_3_0" dir="R" state="M">
        <param key="origId" value="139_-2"/>
    </connection>
    <connection from="-29" to="12" fromLane="0" toLane="0" shape="-8.66,-13.21 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.77,-14.65 -6.60,-14.76 -6.21,-15.00 -5.67,-15.30 -5.13,-15.59 -4.57,-15.86 -4.00,-16.10 -3.42,-16.33 -2.84,-16.53 -2.24,-16.71 -1.64,-16.87 -1.04,-17.00 -0.43,-17.12 0.18,-17.21 0.80,-17.27 1.42,-17.32 2.01,-17.34 2.29,-17.34 2.67,-17.34 3.27,-17.31 3.89,-17.26 4.51,-17.19 5.12,-17.10 5.73,-16.98 6.33,-16.84 6.93,-16.68 7.52,-16.50 8.10,-16.29 8.68,-16.06 9.25,-15.81 9.80,-15.54 10.35,-15.25 10.89,-14.94 11.41,-14.61 11.90,-14.28 12.19,-14.06 14.81,-16.03 15.38,-16.30 15.59,-16.15 15.81,-16.00 16.02,-15.85 16.24,-15.71 16.47,-15.57 16.69,-15.43 16.93,-15.29,0.01 17.16,-15.16,0.01 17.40,-15.03,0.01 17.65,-14.91,0.01 17.90,-14.79,0.02 18.16,-14.68,0.02 18.42,-14.57,0.03 18.69,-14.47,0.03 18.96,-14.37,0.04 19.24,-14.29,0.04 19.52,-14.21,0.05 19.81,-14.14,0.06 20.10,-14.08,0.07 20.44,-14.03,0.07 20.57,-14.00,0.08 21.23,-13.97,0.09 21.69,-13.96,0.10 22.15,-13.94,0.11 22.58,-13.94,0.12" via=":137_4_0" dir="s" state="M">
        <param key="origId" value="147_-4"/>
    </connection>
    <connection from="-29" to="-0" fromLane="0" toLane="0" shape="-8.66,-13.21 -8.24,-13.57 -7.75,-13.96 -7.25,-14.32 -6.77,-14.65 -6.60,-14.76 -6.21,-15.00 -5.67,-15.30 -5.13,-15.59 -4.57,-15.86 -4.00,-16.10 -3.42,-16.33 -2.84,-16.53 -2.24,-16.71 -1.64,-16.87 -1.04,-17.00 -0.43,-17.12 0.18,-17.21 0.80,-17.27 1.42,-17.32 2.01,-17.34 2.29,-17.34 2.67,-17.34 3.27,-17.31 3.89,-17.26 4.51,-17.19 5.12,-17.10 5.73,-16.98 6.33,-16.84 6.93,-16.68 7.52,-16.50 8.10,-16.29 8.68,-16.06 9.25,-15.81 9.80,-15.54 10.35,-15.25 10.89,-14.94 11.41,-14.61 11.90,-14.28 12.22,-14.04 12.69,-13.68 13.17,-13.28 13.63,-12.87 14.08,-12.44 14.51,-12.00 14.92,-11.54 15.32,-11.06 15.70,-10.57 16.06,-10.07 16.41,-9.55 16.74,-9.02 17.04,-8.48 17.33,-7.93 17.59,-7.37 17.84,-6.80 18.06,-6.21 18.27,-5.62 18.45,-5.03 18.61,-4.42 18.74,-3.82 18.86,-3.20 18.95,-2.58 19.02,-1.96 19.06,-1.34 19.08,-0.71 19.08,-0.08 19.05,0.54 19.00,1.17 18.93,1.79 18.83,2.41 18.71,3.03 18.57,3.64 18.40,4.25 18.21,4.85 17.99,5.44 17.76,6.02 17.51,6.59 17.32,6.95 17.20,7.19 16.92,7.72 16.63,8.20" via=":137_5_0" dir="t" state="m">
        <param key="origId" value="167_-4"/>
    </connection>
    <connection from="-3" to="25" fromLane="0" toLane="0" shape="-3.75,22.10,0.15 -3.77,22.00,0.15 -3.84,21.51,0.15 -3.93,21.03,0.14 -4.02,20.55,0.14 -4.11,20.08,0.13 -4.21,19.60,0.13 -4.31,19.13,0.12 -4.41,18.66,0.10 -4.51,18.19,0.09 -4.61,17.71,0.08 -4.70,17.35,0.07 -4.80,17.03,0.06 -4.90,16.73,0.05 -5.01,16.43,0.04 -5.13,16.13,0.03 -5.26,15.84,0.03 -5.40,15.56,0.02 -5.54,15.28,0.02 -5.70,15.01,0.01 -5.87,14.74,0.01 -6.04,14.49 -6.23,14.24 -6.43,14.00 -6.65,13.77 -6.87,13.55 -7.13,13.32 -7.29,13.20 -7.80,12.82 -8.19,12.53 -8.51,12.29 -8.81,12.08 -9.12,11.87 -9.43,11.68 -9.76,11.49 -10.08,11.31 -10.42,11.14 -10.76,10.99,0.01 -11.10,10.84,0.01 -11.45,10.70,0.01 -11.81,10.57,0.02 -12.17,10.46,0.02 -12.54,10.36,0.02 -12.91,10.26,0.03 -13.29,10.19,0.04 -13.67,10.12,0.04 -14.06,10.07,0.05 -14.45,10.03,0.06 -14.84,10.01,0.07 -15.25,10.00,0.08 -16.02,10.02,0.09 -16.50,10.03,0.10 -16.99,10.05,0.11 -17.47,10.07,0.12 -17.96,10.10,0.13 -18.45,10.13,0.13" via=":49_4_0" dir="r" state="m">
        <param key="origId" value="95_-2"/>
    </connection>
    <connection from="-3" to="-8" fromLane="0" toLane="0" shape="-3.75,22.10,0.15 -3.77,21.99,0.15 -3.83,21.61,0.15 -3.91,21.13,0.14 -4.00,20.65,0.14 -4.09,20.18,0.14 -4.19,19.71,0.13 -4.29,19.23,0.12 -4.39,18.76,0.11 -4.49,18.30,0.09 -4.61,17.70,0.08 -4.70,17.35,0.07 -4.80,17.03,0.06 -4.90,16.73,0.05 -5.01,16.43,0.04 -5.13,16.13,0.03 -5.26,15.84,0.03 -5.40,15.56,0.02 -5.54,15.28,0.02 -5.70,15.01,0.01 -5.87,14.74,0.01 -6.04,14.49 -6.23,14.24 -6.43,14.00 -6.65,13.77 -6.87,13.55 -7.13,13.32 -7.29,13.20 -7.82,12.80 -6.65,10.38 -5.95,8.77 -6.30,8.45 -6.64,8.12 -6.96,7.79 -7.28,7.43 -7.57,7.07 -7.86,6.70 -8.13,6.31 -8.38,5.92 -8.63,5.52 -8.85,5.11 -9.06,4.69 -9.26,4.26 -9.44,3.83 -9.60,3.39 -9.74,2.94 -9.87,2.49 -9.98,2.03 -10.08,1.57 -10.16,1.11 -10.22,0.64 -10.26,0.18 -10.28,-0.29 -10.29,-0.76 -10.28,-1.23 -10.26,-1.70 -10.21,-2.17 -10.15,-2.63 -10.07,-3.10 -9.97,-3.56 -9.86,-4.01 -9.73,-4.46 -9.58,-4.91 -9.42,-5.35 -9.24,-5.78 -9.04,-6.21 -8.83,-6.63 -8.60,-7.04 -8.35,-7.45" via=":49_5_0" dir="s" state="m">
        <param key="origId" value="98_-2"/>
    </connection>
    <connection from="-5#0" to="-5#1" fromLane="0" toLane="0" via=":5#1_0_0" dir="l" state="M"/>
    <connection from="-5#1" to="-0" fromLane="0" toLane="0" shape="25.42,-2.44,0.12 24.52,-2.01,0.11 24.07,-1.80,0.10 23.69,-1.60,0.09 23.34,-1.40,0.08 23.00,-1.18,0.07 22.67,-0.95,0.07 22.34,-0.72,0.06 22.03,-0.47,0.05 21.73,-0.21,0.04 21.45,0.06,0.04 21.17,0.33,0.03 20.90,0.62,0.03 20.64,0.91,0.02 20.40,1.21,0.02 20.17,1.52,0.01 19.94,1.83,0.01 19.73,2.15,0.01 19.53,2.47,0.01 19.34,2.80 19.16,3.13 19.00,3.47 18.84,3.81 17.31,6.98 17.02,7.53 16.72,8.04 16.58,8.29" via=":137_0_0" dir="s" state="M">
        <param key="origId" value="195_-2"/>
    </connection>
    <connection from="-7" to="-8" fromLane="0" toLane="0" shape="-20.88,1.56,0.14 -20.45,1.32,0.13 -20.03,1.08,0.13 -19.61,0.84,0.12 -19.19,0.59,0.11 -18.67,0.27,0.10 -18.31,0.03,0.09 -17.97,-0.21,0.08 -17.64,-0.46,0.08 -17.32,-0.72,0.07 -17.01,-1.00,0.06 -16.72,-1.28,0.05 -16.43,-1.57,0.04 -16.16,-1.87,0.04 -15.89,-2.18,0.03 -15.64,-2.50,0.03 -15.40,-2.82,0.02 -15.17,-3.15,0.02 -14.95,-3.48,0.01 -14.74,-3.82,0.01 -14.55,-4.16,0.01 -14.36,-4.51 -14.18,-4.87 -14.05,-5.16 -12.37,-8.54 -12.07,-9.07 -11.78,-9.55" via=":49_3_0" dir="s" state="M">
        <param key="origId" value="113_-2"/>
    </connection>
    <connection from="-8" to="-29" fromLane="0" toLane="0" via=":8.29_0_0" dir="s" state="M"/>
    <connection from="-9" to="22" fromLane="0" toLane="0" shape="10.95,-73.15,0.14 10.78,-71.06,0.14 9.97,-67.17,0.14 8.36,-65.80,0.14 8.28,-64.80,0.14 8.21,-63.80,0.14 8.07,-61.80,0.14 7.97,-60.31,0.14 7.87,-58.81,0.14 7.75,-56.81,0.14 7.66,-55.31,0.14 7.64,-54.86,0.14 6.87,-40.83,0.14 6.82,-39.83,0.14 6.77,-38.83,0.14 6.72,-37.83,0.14 6.68,-36.83,0.14 6.65,-36.10,0.14" via=":126_0_0" dir="s" state="M">
        <param key="origId" value="127_-1"/>
    </connection>
    <connection from="12" to="17" fromLane="0" toLane="0" shape="29.09,-13.85,0.14 29.56,-13.95,0.14 30.01,-14.06,0.14 30.47,-14.17,0.14 31.93,-10.79,0.14 32.59,-10.46,0.14 33.08,-10.59,0.14 33.56,-10.72,0.14 34.05,-10.84,0.14 34.53,-10.95,0.14 35.02,-11.06,0.14 35.51,-11.17,0.14 36.00,-11.27,0.14 36.49,-11.37,0.14 36.98,-11.46,0.14 37.47,-11.55,0.14 37.97,-11.63,0.14 38.46,-11.70,0.14 38.96,-11.77,0.14 44.72,-12.58,0.14 45.21,-12.65,0.14 45.71,-12.72,0.14 46.20,-12.80,0.14 46.69,-12.88,0.14 47.19,-12.97,0.14 47.68,-13.05,0.14 48.17,-13.14,0.14 48.66,-13.24,0.14 49.15,-13.33,0.14 49.64,-13.43,0.14 50.13,-13.54,0.14 50.62,-13.64,0.14 51.11,-13.75,0.14 51.60,-13.86,0.14 52.08,-13.98,0.14 52.57,-14.10,0.14 53.05,-14.22,0.14 53.54,-14.34,0.14 54.02,-14.47,0.14 54.50,-14.60,0.14 54.99,-14.73,0.14 55.47,-14.87,0.14 55.95,-15.00,0.14 56.43,-15.15,0.14 56.91,-15.29,0.14 57.38,-15.44,0.14 56.60,-19.53,0.14 58.46,-20.62,0.14" via=":30_1_0" dir="s" state="M">
        <param key="origId" value="32_1"/>
    </connection>
    <connection from="16" to="-16" fromLane="0" toLane="0" via=":26.16_0_0" dir="t" state="M"/>
    <connection from="17" to="-27" fromLane="0" toLane="0" via=":27.17_1_0" dir="s" state="M"/>
    <connection from="18#0" to="16" fromLane="0" toLane="0" shape="3.26,30.09,0.15 3.18,30.58,0.15 3.02,31.56,0.15 2.94,32.05,0.15 2.83,32.73,0.15 2.67,33.73,0.15 2.50,34.72,0.15 2.33,35.72,0.15 2.15,36.72,0.15 1.96,37.71,0.15 1.77,38.71,0.15 0.01,47.57,0.15 -0.18,48.55,0.15 -0.47,50.02,0.15 -0.84,51.97,0.15 -1.03,52.95,0.15 -3.71,67.49,0.15 -4.09,69.56,0.15" via=":39_0_0" dir="s" state="M">
        <param key="origId" value="41_1"/>
    </connection>
    <connection from="18#1" to="18#0" fromLane="0" toLane="0" via=":18#1_0_0" dir="s" state="M"/>
    <connection from="20" to="12" fromLane="0" toLane="0" shape="8.53,-22.45 8.60,-21.02 8.63,-20.67 8.67,-20.30 8.73,-19.94 8.79,-19.58 8.87,-19.24 8.96,-18.89 9.06,-18.56 9.17,-18.23 9.29,-17.90 9.42,-17.58 9.57,-17.26 9.71,-16.98 9.87,-16.68 10.05,-16.38 10.23,-16.10 10.43,-15.82 10.64,-15.54 10.86,-15.28 11.09,-15.03 11.34,-14.78 11.59,-14.55 11.89,-14.30 12.20,-14.06 12.96,-13.49 13.11,-13.37 13.45,-13.13 13.77,-12.91 14.10,-12.70 14.43,-12.50 14.77,-12.30 15.12,-12.12 15.47,-11.95 15.83,-11.79,0.01 16.20,-11.64,0.01 16.57,-11.50,0.01 16.94,-11.37,0.02 17.32,-11.25,0.02 17.71,-11.14,0.02 18.10,-11.05,0.03 18.49,-10.97,0.03 18.89,-10.90,0.04 19.29,-10.85,0.05 19.70,-10.81,0.05 20.10,-10.78,0.06 20.51,-10.77,0.07 20.94,-10.77,0.08 21.56,-10.79,0.09 22.04,-10.81,0.10 22.52,-10.84,0.11 23.01,-10.87,0.12" via=":137_1_0" dir="r" state="m">
        <param key="origId" value="182_1"/>
    </connection>
    <connection from="20" to="-0" fromLane="0" toLane="0" shape="11.70,-22.06 11.97,-20.62 12.07,-20.40 12.18,-20.19 12.28,-20.00 12.38,-19.82 12.48,-19.65 12.58,-19.49 12.67,-19.33 12.76,-19.18 12.85,-19.03 12.93,-18.88 13.02,-18.73 13.09,-18.62 13.18,-18.47 13.26,-18.33 13.35,-18.20 13.44,-18.06 13.53,-17.93 13.63,-17.80 13.73,-17.67 13.83,-17.54 13.94,-17.41 13.48,-16.39 12.23,-14.03 12.70,-13.67 13.17,-13.28 13.63,-12.87 14.08,-12.44 14.51,-11.99 14.93,-11.53 15.32,-11.06 15.71,-10.57 16.07,-10.06 16.41,-9.55 16.74,-9.02 17.04,-8.48 17.33,-7.92 17.60,-7.36 17.84,-6.79 18.07,-6.21 18.26,-5.64 18.45,-5.04 18.61,-4.40 18.75,-3.79 18.86,-3.19 18.92,-2.77 19.00,-2.17 19.05,-1.55 19.08,-0.92 19.08,-0.30 19.06,0.33 19.02,0.96 18.96,1.58 18.87,2.20 18.76,2.82 18.62,3.43 18.46,4.04 18.28,4.65 18.07,5.24 17.84,5.83 17.59,6.40 17.33,6.94 17.17,7.25 16.89,7.77 16.60,8.25" via=":137_2_0" dir="s" state="m">
        <param key="origId" value="187_2"/>
    </connection>
    <connection from="22" to="-10" fromLane="0" toLane="0" via=":22.10_0_0" dir="s" state="M"/>
    <connection from="24" to="9" fromLane="0" toLane="0" shape="2.28,-36.58 2.41,-37.41 2.56,-38.40 2.64,-38.91 3.04,-41.30 3.36,-43.20,0.01 3.69,-45.10,0.02 4.01,-46.99,0.03 4.33,-48.89,0.04 4.66,-50.78,0.06 4.89,-52.12,0.08 5.05,-53.10,0.09 5.29,-54.58,0.10 5.38,-55.15,0.11 5.44,-55.55,0.11 5.59,-56.54,0.12 5.74,-57.52,0.12 5.88,-58.50,0.13 6.08,-59.98,0.14 6.21,-60.97,0.14 6.34,-61.95,0.14 6.52,-63.43,0.14 6.69,-64.91,0.14 6.79,-65.90,0.14 6.95,-67.38,0.14 7.04,-68.37,0.14 7.13,-69.36,0.14 7.26,-70.85,0.14 7.30,-71.34,0.14 7.46,-73.43,0.14" via=":126_1_0" dir="s" state="M">
        <param key="origId" value="134_1"/>
    </connection>
    <connection from="25" to="4" fromLane="0" toLane="0" via=":4.25_0_0" dir="s" state="M"/>
    <connection from="27" to="-17" fromLane="0" toLane="0" via=":27.17_0_0" dir="s" state="M"/>
    <connection from="28" to="-28" fromLane="0" toLane="0" via=":28.14_0_0" dir="t" state="M"/>
    <connection from="4" to="28" fromLane="0" toLane="0" shape="-30.05,12.24,0.14 -39.28,14.43,0.14 -40.25,14.66,0.14 -41.70,15.01,0.14 -47.07,16.34,0.14 -53.24,17.86,0.14 -53.70,17.97,0.14 -54.16,18.09,0.14 -54.62,18.22,0.14 -55.08,18.35,0.14 -55.53,18.49,0.14 -55.99,18.63,0.14 -56.45,18.77,0.14 -57.01,18.96,0.14 -58.43,19.42,0.14" via=":115_0_0" dir="s" state="M">
        <param key="origId" value="116_1"/>
    </connection>
    <connection from="9" to="-9" fromLane="0" toLane="0" via=":9.begin_0_0" dir="t" state="M"/>

    <connection from=":115_0" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":115_1" to="-15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_0" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":126_1" to="9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_0" to="-0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_1" to="12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":137_2" to="-0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_3" to="-11" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":137_4" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":137_5" to="-0" fromLane="0" toLane="0" via=":137_6_0" dir="t" state="m"/>
    <connection from=":137_6" to="-0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":18#1_0" to="18#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20.10_0" to="20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22.10_0" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23.0_0" to="-23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24.11_0" to="24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26.16_0" to="-16" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":27.13_0" to="27" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":27.17_0" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27.17_1" to="-27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28.14_0" to="-28" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3.21_0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_0" to="-5#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_1" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_0" to="16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_1" to="-21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4.25_0" to="4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_0" to="18#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_1" to="25" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":49_2" to="-8" fromLane="0" toLane="0" via=":49_6_0" dir="t" state="m"/>
    <connection from=":49_6" to="-8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":49_3" to="-8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":49_4" to="25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":49_5" to="-8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5#1_0" to="-5#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7.15_0" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.29_0" to="-29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9.begin_0" to="-9" fromLane="0" toLane="0" dir="t" state="M"/>

</net>
