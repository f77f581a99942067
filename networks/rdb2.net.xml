<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T13:49:02.027816+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <opendrive-files value="/work/shared/reference/ogrit_maps/rdb2.xodr"/>
    </input>

    <output>
        <output-file value="rdb2.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-298.64,-331.26,163.10,307.80" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.38910106975534 +lon_0=10.73518457232725 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m  +vunits=m +no_defs "/>

    <type id="driving" priority="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.65"/>

    <edge id=":13.end_0" function="internal">
        <lane id=":13.end_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.26" length="6.27" width="4.12" shape="165.03,201.98,0.08 164.91,203.91,0.08 164.26,204.91,0.08 163.06,204.99,0.08 161.32,204.14,0.08"/>
    </edge>
    <edge id=":14.0_0" function="internal">
        <lane id=":14.0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.32" width="3.50" shape="-70.61,-71.45,0.08 -70.82,-71.70,0.08"/>
    </edge>
    <edge id=":14.0_1" function="internal">
        <lane id=":14.0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.29" width="3.50" shape="-65.38,-76.10,0.08 -65.20,-75.89,0.08"/>
        <lane id=":14.0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.29" width="3.50" shape="-68.10,-73.90,0.08 -67.91,-73.67,0.08"/>
    </edge>
    <edge id=":193_0" function="internal">
        <lane id=":193_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="163.87" width="4.00" shape="110.37,-213.26,0.04 39.32,-70.28,0.04 38.38,-68.40,0.04 37.44,-66.51,0.04">
            <param key="origId" value="202_-1"/>
        </lane>
    </edge>
    <edge id=":193_1" function="internal">
        <lane id=":193_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="163.68" width="3.80" shape="33.95,-68.26,0.04 34.89,-70.14,0.04 35.83,-72.02,0.04 52.17,-104.87,0.04 52.83,-106.20,0.04 53.49,-107.55,0.04 53.92,-108.44,0.04 54.36,-109.34,0.04 87.51,-178.09,0.04 88.15,-179.44,0.04 89.01,-181.24,0.04 89.65,-182.59,0.04 105.09,-215.67,0.04">
            <param key="origId" value="199_-1"/>
        </lane>
    </edge>
    <edge id=":2.16_0" function="internal">
        <lane id=":2.16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.31" width="3.50" shape="-159.53,290.93 -159.69,291.20"/>
    </edge>
    <edge id=":2.16_1" function="internal">
        <lane id=":2.16_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.28" width="3.50" shape="-162.70,289.41 -162.56,289.17"/>
    </edge>
    <edge id=":2.begin_0" function="internal">
        <lane id=":2.begin_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="-170.59,308.73 -172.03,309.38 -173.00,309.28 -173.51,308.45 -173.55,306.87"/>
    </edge>
    <edge id=":212_0" function="internal">
        <lane id=":212_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="20.66" width="5.43" shape="-31.61,-36.99,0.08 -30.95,-36.21,0.08 -30.58,-35.77,0.08 -30.26,-35.39,0.08 -29.44,-34.44,0.08 -29.12,-34.08,0.08 -28.80,-33.74,0.08 -28.47,-33.40,0.08 -28.13,-33.06,0.08 -27.78,-32.74,0.08 -27.43,-32.42,0.08 -27.08,-32.10,0.08 -26.72,-31.80,0.08 -26.35,-31.50,0.08 -25.98,-31.20,0.08 -25.61,-30.92,0.08 -25.23,-30.64,0.08 -24.84,-30.36,0.08 -24.45,-30.09,0.08 -24.06,-29.83,0.08 -23.67,-29.58,0.08 -23.27,-29.33,0.08 -22.86,-29.09,0.08 -22.46,-28.85,0.08 -22.05,-28.62,0.08 -21.86,-28.51,0.08 -21.65,-28.40,0.08 -21.23,-28.17,0.08 -20.82,-27.96,0.08 -20.40,-27.75,0.08 -19.98,-27.54,0.08 -19.73,-27.42,0.08 -19.32,-27.24,0.08 -18.92,-27.06,0.08 -18.52,-26.90,0.08 -18.11,-26.75,0.08 -17.70,-26.60,0.08 -17.29,-26.46,0.08 -16.88,-26.34,0.08 -16.46,-26.22,0.08 -16.05,-26.11,0.08 -15.63,-26.01,0.08 -15.21,-25.92,0.08 -14.75,-25.84,0.08">
            <param key="origId" value="221_-1"/>
        </lane>
    </edge>
    <edge id=":212_1" function="internal">
        <lane id=":212_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="22.61" width="4.17" shape="-34.29,-34.74,0.08 -33.64,-33.97,0.08 -32.93,-33.13,0.08 -32.61,-32.76,0.08 -32.29,-32.39,0.08 -31.97,-32.03,0.08 -31.64,-31.67,0.08 -31.31,-31.31,0.08 -30.98,-30.96,0.08 -30.64,-30.61,0.08 -30.30,-30.27,0.08 -29.95,-29.93,0.08 -29.61,-29.59,0.08 -29.23,-29.22,0.08 -28.87,-28.89,0.08 -28.52,-28.55,0.08 -28.16,-28.22,0.08 -27.80,-27.89,0.08 -27.44,-27.57,0.08 -27.08,-27.24,0.08 -26.71,-26.92,0.08 -26.35,-26.60,0.08 -25.98,-26.28,0.08 -25.71,-26.06,0.08 -24.12,-24.69,0.08 -21.17,-22.23,0.08 -20.63,-21.79,0.08 -19.85,-21.16,0.08 -17.70,-19.44,0.08">
            <param key="origId" value="213_-1"/>
        </lane>
    </edge>
    <edge id=":226_0" function="internal">
        <lane id=":226_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="31.90" width="3.50" shape="-11.84,36.32 -14.90,42.05 -15.85,43.82 -16.57,45.14 -17.53,46.90 -18.26,48.22 -19.24,49.98 -25.17,60.58 -25.47,61.10 -25.95,61.97 -26.19,62.41 -26.48,62.94 -26.97,63.82 -27.22,64.27">
            <param key="origId" value="227_1"/>
        </lane>
    </edge>
    <edge id=":226_1" function="internal">
        <lane id=":226_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="31.25" width="4.00" shape="-30.70,62.29 -30.46,61.86 -29.98,61.00 -29.69,60.48 -28.68,58.64 -26.59,54.83 -26.35,54.40 -26.13,53.97 -25.90,53.54 -25.68,53.11 -25.46,52.68 -25.24,52.24 -25.02,51.81 -24.81,51.37 -24.61,50.93 -24.40,50.49 -24.20,50.05 -24.00,49.61 -23.81,49.16 -23.61,48.72 -23.42,48.27 -23.24,47.82 -23.06,47.37 -22.88,46.92 -22.47,45.89 -22.28,45.41 -22.09,44.94 -21.90,44.47 -21.71,44.00 -21.51,43.53 -21.32,43.06 -21.12,42.59 -20.91,42.13 -20.71,41.66 -20.51,41.19 -20.30,40.73 -20.09,40.27 -19.88,39.80 -19.66,39.34 -19.45,38.88 -18.86,37.63 -18.44,36.73 -18.03,35.83 -17.62,34.93 -17.26,34.11">
            <param key="origId" value="234_-1"/>
        </lane>
    </edge>
    <edge id=":23.14_0" function="internal">
        <lane id=":23.14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-296.21,-325.90,0.08 -296.31,-326.01,0.08"/>
    </edge>
    <edge id=":23.14_1" function="internal">
        <lane id=":23.14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-291.08,-330.66,0.08 -290.98,-330.55,0.08"/>
        <lane id=":23.14_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-293.69,-328.34,0.08 -293.59,-328.22,0.08"/>
    </edge>
    <edge id=":23.end_0" function="internal">
        <lane id=":23.end_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="-299.95,-330.10,0.08 -300.17,-331.66,0.08 -299.80,-332.57,0.08 -298.86,-332.82,0.08 -297.33,-332.42,0.08"/>
    </edge>
    <edge id=":237_0" function="internal">
        <lane id=":237_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="27.15" width="4.00" shape="8.68,-31.12,0.08 9.11,-31.35,0.08 9.52,-31.56,0.08 9.92,-31.79,0.08 10.32,-32.01,0.08 10.71,-32.25,0.08 11.11,-32.49,0.08 11.49,-32.74,0.08 11.88,-32.99,0.08 12.26,-33.25,0.08 12.64,-33.51,0.08 13.01,-33.78,0.08 13.38,-34.06,0.08 13.75,-34.34,0.08 14.11,-34.63,0.07 14.46,-34.92,0.07 14.82,-35.22,0.07 15.16,-35.53,0.07 15.51,-35.84,0.07 15.85,-36.15,0.07 16.18,-36.48,0.07 16.35,-36.64,0.07 16.69,-36.98,0.06 17.02,-37.32,0.06 17.34,-37.66,0.06 17.66,-38.01,0.06 17.97,-38.36,0.06 18.28,-38.71,0.05 18.58,-39.07,0.05 18.88,-39.43,0.05 19.17,-39.80,0.05 19.46,-40.17,0.04 19.74,-40.55,0.04 20.02,-40.93,0.04 20.29,-41.31,0.04 20.55,-41.70,0.04 20.81,-42.09,0.04 21.07,-42.49,0.04 21.32,-42.89,0.04 21.56,-43.29,0.04 21.80,-43.70,0.04 22.03,-44.11,0.04 22.25,-44.52,0.04 22.48,-44.94,0.04 22.60,-45.19,0.04 24.39,-49.78,0.04 25.33,-51.66,0.04">
            <param key="origId" value="238_-1"/>
        </lane>
    </edge>
    <edge id=":237_1" function="internal">
        <lane id=":237_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="27.36" width="4.00" shape="12.67,-27.44,0.04 16.93,-35.10,0.04 17.67,-36.42,0.04 18.59,-38.04,0.04 19.09,-38.91,0.04 19.52,-39.65,0.04 20.02,-40.52,0.04 20.90,-42.03,0.04 21.14,-42.45,0.04 21.38,-42.87,0.04 21.61,-43.29,0.04 21.84,-43.71,0.04 22.06,-44.14,0.04 22.29,-44.57,0.04 22.50,-45.00,0.04 22.71,-45.42,0.04 24.75,-49.61,0.04 25.67,-51.50,0.04">
            <param key="origId" value="242_-1"/>
        </lane>
    </edge>
    <edge id=":24.21_0" function="internal">
        <lane id=":24.21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.10" width="4.00" shape="22.84,-35.11,0.04 22.84,-35.10,0.04"/>
    </edge>
    <edge id=":246_0" function="internal">
        <lane id=":246_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.89" width="4.80" shape="-14.37,4.20 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.27 -14.63,0.10 -14.60,-0.34 -14.58,-0.77 -14.57,-1.17 -14.57,-1.58 -14.57,-1.98 -14.59,-2.38 -14.61,-2.79 -14.65,-3.19 -14.69,-3.60 -14.75,-4.00 -14.81,-4.41 -14.89,-4.81 -14.98,-5.21 -15.07,-5.61,0.01 -15.18,-6.01,0.01 -15.31,-6.43,0.01 -15.36,-6.59,0.01 -15.51,-7.01,0.02 -15.66,-7.41,0.02 -15.82,-7.81,0.03 -16.00,-8.21,0.03 -16.18,-8.60,0.04 -16.37,-8.99,0.04 -16.58,-9.38,0.05 -16.79,-9.76,0.05 -17.02,-10.13,0.06 -17.26,-10.50,0.06 -17.52,-10.88,0.06 -17.62,-11.03,0.06">
            <param key="origId" value="297_-2"/>
        </lane>
    </edge>
    <edge id=":246_1" function="internal">
        <lane id=":246_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="39.00" width="4.30" shape="-14.37,4.20 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.26 -14.62,0.06 -14.59,-0.40 -14.53,-1.01 -14.44,-1.62 -14.33,-2.23 -14.20,-2.83 -14.04,-3.43 -13.86,-4.03 -13.67,-4.61 -13.44,-5.19 -13.20,-5.76 -12.94,-6.32 -12.66,-6.86 -12.36,-7.40 -12.03,-7.93 -11.70,-8.43 -11.45,-8.78 -11.31,-8.97 -10.96,-9.43 -10.56,-9.90 -10.15,-10.36 -9.74,-10.78 -9.58,-10.94 -9.27,-11.24 -8.82,-11.64 -8.34,-12.03 -7.86,-12.41 -7.36,-12.76 -6.84,-13.10 -6.32,-13.42 -5.78,-13.72 -5.23,-14.00 -4.68,-14.26 -4.11,-14.50 -3.54,-14.72 -2.96,-14.92 -2.37,-15.10 -1.81,-15.25 -2.29,-18.35 -1.37,-19.03 -1.05,-19.09 -0.77,-19.15 -0.49,-19.21 -0.21,-19.28 0.08,-19.35 0.36,-19.43 0.64,-19.51 0.92,-19.60 1.20,-19.70 1.49,-19.80 1.77,-19.92 2.05,-20.04,0.01 2.33,-20.17,0.01 2.61,-20.30,0.01 2.88,-20.45,0.01 3.15,-20.60,0.01 3.42,-20.77,0.01 3.69,-20.94,0.02 3.96,-21.13,0.02 4.22,-21.33,0.02 4.54,-21.61,0.02 4.87,-21.92,0.03 5.20,-22.22,0.03 5.53,-22.53,0.03 5.86,-22.86,0.03 6.03,-23.02,0.03 6.45,-23.46,0.04">
            <param key="origId" value="299_-4"/>
        </lane>
    </edge>
    <edge id=":246_2" function="internal">
        <lane id=":246_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="38.56" width="7.19" shape="-14.37,4.20 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.26 -14.62,0.05 -14.58,-0.51 -14.51,-1.13 -14.42,-1.74 -14.30,-2.35 -14.17,-2.95 -14.01,-3.55 -13.83,-4.14 -13.62,-4.73 -13.40,-5.30 -13.15,-5.87 -12.89,-6.43 -12.60,-6.97 -12.30,-7.50 -12.04,-7.93 -11.71,-8.42 -11.43,-8.81 -11.07,-9.29 -10.68,-9.77 -10.27,-10.23 -9.86,-10.66 -9.58,-10.94 -9.15,-11.34 -8.69,-11.75 -8.21,-12.14 -7.72,-12.51 -7.21,-12.86 -6.70,-13.19 -6.17,-13.51 -5.63,-13.80 -5.08,-14.08 -4.52,-14.33 -3.95,-14.57 -3.38,-14.78 -2.80,-14.97 -2.20,-15.14 -1.58,-15.30 -0.97,-15.43 -0.37,-15.53 0.24,-15.62 0.85,-15.68 1.47,-15.72 2.08,-15.73 2.69,-15.73 3.28,-15.70 3.53,-15.68 3.93,-15.65 4.53,-15.57 5.14,-15.48 5.74,-15.37 6.34,-15.23 6.94,-15.07 7.53,-14.89 8.11,-14.70 8.67,-14.49 8.94,-14.37 9.27,-14.23 9.80,-13.99 10.09,-13.84 10.39,-13.70 10.79,-13.48">
            <param key="origId" value="267_-4"/>
        </lane>
    </edge>
    <edge id=":246_6" function="internal">
        <lane id=":246_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="12.47" width="7.19" shape="10.79,-13.48 10.88,-13.43 11.12,-13.29 11.62,-12.99 12.14,-12.65 12.64,-12.29 13.14,-11.91 13.62,-11.51 14.09,-11.10 14.54,-10.67 14.98,-10.22 15.39,-9.76 15.80,-9.27 16.18,-8.78 16.55,-8.27 16.89,-7.74 17.22,-7.20 17.52,-6.65 17.80,-6.08 18.06,-5.51 18.30,-4.92 18.50,-4.37 18.58,-4.12">
            <param key="origId" value="267_-4"/>
        </lane>
    </edge>
    <edge id=":246_3" function="internal">
        <lane id=":246_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="12.48" width="7.19" shape="15.75,-16.13,0.03 15.65,-15.65,0.03 15.57,-15.20,0.02 15.52,-14.80,0.02 15.48,-14.40,0.02 15.46,-14.01,0.02 15.46,-13.61,0.02 15.47,-13.22,0.01 15.49,-12.83,0.01 15.53,-12.44,0.01 15.59,-12.06,0.01 15.65,-11.68,0.01 15.73,-11.30,0.01 15.82,-10.93 15.92,-10.57 16.04,-10.21 16.16,-9.85 16.30,-9.50 16.44,-9.16 16.61,-8.79 16.67,-8.68 18.09,-5.42 18.31,-4.83 18.54,-4.25">
            <param key="origId" value="248_-1"/>
        </lane>
    </edge>
    <edge id=":246_4" function="internal">
        <lane id=":246_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.31" length="22.53" width="4.30" shape="-11.46,-15.56,0.08 -10.95,-15.41,0.07 -10.52,-15.30,0.07 -10.10,-15.19,0.07 -9.68,-15.10,0.06 -9.25,-15.01,0.06 -8.84,-14.94,0.05 -8.41,-14.87,0.04 -8.02,-14.81,0.04 -7.63,-14.77,0.03 -7.24,-14.73,0.03 -6.85,-14.70,0.02 -6.46,-14.68,0.02 -6.07,-14.67,0.01 -5.68,-14.66,0.01 -5.29,-14.67,0.01 -4.90,-14.70,0.01 -4.52,-14.73 -4.13,-14.77 -3.75,-14.83 -3.33,-14.91 -3.18,-14.94 -1.58,-15.30 -0.54,-15.53 -0.13,-15.63 0.26,-15.73 0.64,-15.84 1.03,-15.95 1.41,-16.08 1.79,-16.23 2.16,-16.38 2.54,-16.54 2.90,-16.71 3.27,-16.89 3.62,-17.09 3.98,-17.29,0.01 4.33,-17.51,0.01 4.67,-17.74,0.01 5.01,-17.97,0.01 5.33,-18.22,0.01 5.66,-18.48,0.01 5.97,-18.75,0.02 6.28,-19.04,0.02 6.57,-19.32,0.02 6.89,-19.65,0.02 7.22,-20.00,0.03 7.55,-20.35,0.03 7.87,-20.70,0.03 8.19,-21.06,0.03 8.36,-21.26,0.03 8.76,-21.73,0.04">
            <param key="origId" value="313_-1"/>
        </lane>
    </edge>
    <edge id=":246_5" function="internal">
        <lane id=":246_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="30.69" width="7.19" shape="-11.46,-15.56,0.08 -10.95,-15.41,0.07 -10.52,-15.30,0.07 -10.10,-15.19,0.07 -9.68,-15.10,0.06 -9.25,-15.01,0.06 -8.84,-14.94,0.05 -8.41,-14.87,0.04 -8.02,-14.81,0.04 -7.63,-14.77,0.03 -7.24,-14.73,0.03 -6.85,-14.70,0.02 -6.46,-14.68,0.02 -6.07,-14.67,0.01 -5.68,-14.66,0.01 -5.29,-14.67,0.01 -4.90,-14.70,0.01 -4.52,-14.73 -4.13,-14.77 -3.75,-14.83 -3.33,-14.91 -3.18,-14.94 -0.87,-12.25 0.02,-10.29 0.43,-10.36 0.85,-10.42 1.27,-10.46 1.69,-10.49 2.11,-10.50 2.53,-10.49 2.97,-10.47 3.08,-10.46 3.36,-10.43 3.79,-10.38 4.21,-10.31 4.62,-10.23 5.03,-10.13 5.43,-10.02 5.84,-9.89 6.23,-9.75 6.64,-9.59 6.78,-9.52 7.00,-9.43 7.40,-9.23 7.57,-9.14 7.75,-9.05 8.14,-8.81 8.59,-8.52 8.93,-8.28 9.27,-8.03 9.60,-7.76 9.91,-7.48 10.22,-7.19 10.51,-6.89 10.79,-6.57 11.06,-6.25 11.32,-5.92 11.57,-5.58 11.80,-5.23 12.02,-4.87 12.23,-4.50 12.43,-4.13 12.61,-3.75 12.77,-3.36 12.92,-2.96 13.07,-2.54">
            <param key="origId" value="290_-1"/>
        </lane>
    </edge>
    <edge id=":25.12_0" function="internal">
        <lane id=":25.12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="2.90" width="4.00" shape="57.92,57.95,0.08 56.25,55.57,0.08"/>
    </edge>
    <edge id=":25.12_1" function="internal">
        <lane id=":25.12_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="2.97" width="4.47" shape="59.84,52.88,0.08 60.33,53.61,0.08 60.62,54.14,0.08 60.89,54.68,0.08 61.38,55.41,0.08"/>
    </edge>
    <edge id=":25.13_0" function="internal">
        <lane id=":25.13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.29" width="4.12" shape="155.34,193.85,0.08 155.19,193.60,0.08"/>
    </edge>
    <edge id=":25.13_1" function="internal">
        <lane id=":25.13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.47" shape="158.89,191.43,0.08 159.05,191.70,0.08"/>
    </edge>
    <edge id=":26.19_0" function="internal">
        <lane id=":26.19_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="3.11" width="5.74" shape="25.41,22.04,0.08 24.64,21.57,0.08 24.01,21.40,0.08 23.39,21.23,0.08 22.61,20.77,0.08"/>
    </edge>
    <edge id=":29.24_0" function="internal">
        <lane id=":29.24_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.29" width="4.00" shape="18.41,-24.76,0.04 18.29,-24.49,0.04"/>
    </edge>
    <edge id=":3.1_0" function="internal">
        <lane id=":3.1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="0.30" width="4.50" shape="39.57,27.54,0.08 39.76,27.77,0.08"/>
    </edge>
    <edge id=":30.18_0" function="internal">
        <lane id=":30.18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="3.06" width="4.96" shape="5.33,-29.75,0.08 8.17,-30.87,0.08"/>
    </edge>
    <edge id=":31.20_0" function="internal">
        <lane id=":31.20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.99" width="6.50" shape="-14.08,5.35 -14.17,5.07 -14.23,4.88 -14.29,4.69 -14.34,4.40"/>
    </edge>
    <edge id=":32.17_0" function="internal">
        <lane id=":32.17_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="3.02" width="4.19" shape="-21.40,-14.74,0.08 -22.02,-15.38,0.08 -22.39,-15.88,0.08 -22.76,-16.37,0.08 -23.37,-17.02,0.08"/>
    </edge>
    <edge id=":35.28_0" function="internal">
        <lane id=":35.28_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.26" width="4.30" shape="12.43,-27.00,0.04 12.56,-27.23,0.04"/>
    </edge>
    <edge id=":36.18_0" function="internal">
        <lane id=":36.18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="2.88" width="5.31" shape="-6.32,-26.19,0.08 -3.46,-26.58,0.08"/>
    </edge>
    <edge id=":37_0" function="internal">
        <lane id=":37_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.24" width="3.50" shape="-46.66,-44.30,0.08 -47.93,-45.99,0.08 -47.98,-46.06,0.08 -48.28,-46.45,0.08 -48.58,-46.84,0.08 -48.88,-47.23,0.08 -49.22,-47.68,0.08">
            <param key="origId" value="43_1"/>
        </lane>
    </edge>
    <edge id=":37_1" function="internal">
        <lane id=":37_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.31" width="3.50" shape="-43.42,-52.18,0.08 -43.08,-51.74,0.08 -42.76,-51.33,0.08 -42.44,-50.91,0.08 -42.13,-50.50,0.08 -42.06,-50.41,0.08 -40.79,-48.73,0.08">
            <param key="origId" value="38_-2"/>
        </lane>
        <lane id=":37_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.31" width="3.50" shape="-46.18,-50.03,0.08 -45.84,-49.60,0.08 -45.53,-49.19,0.08 -45.22,-48.79,0.08 -44.92,-48.39,0.08 -44.85,-48.30,0.08 -43.59,-46.63,0.08">
            <param key="origId" value="38_-1"/>
        </lane>
    </edge>
    <edge id=":4.34_0" function="internal">
        <lane id=":4.34_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="2.61" width="7.20" shape="18.58,-4.12 18.79,-3.37 18.92,-2.86 19.03,-2.34 19.16,-1.57"/>
    </edge>
    <edge id=":46_0" function="internal">
        <lane id=":46_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.18" width="4.30" shape="46.84,43.55,0.08 45.52,41.92,0.08 44.83,41.08,0.08 44.19,40.32,0.08">
            <param key="origId" value="51_1"/>
        </lane>
    </edge>
    <edge id=":46_1" function="internal">
        <lane id=":46_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.33" width="4.98" shape="47.45,37.54,0.08 48.33,38.24,0.08 48.63,38.62,0.08 49.01,39.08,0.08 50.34,40.73,0.08">
            <param key="origId" value="47_-1"/>
        </lane>
    </edge>
    <edge id=":5.22_0" function="internal">
        <lane id=":5.22_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="3.03" width="4.00" shape="-7.20,27.69 -8.66,30.35"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.20" length="23.26" width="4.00" shape="15.43,19.51,0.05 15.16,19.47,0.05 14.89,19.43,0.04 14.62,19.39,0.04 14.37,19.35,0.03 14.11,19.32,0.03 13.86,19.28,0.02 13.61,19.25,0.02 13.36,19.22,0.01 13.11,19.20,0.01 12.93,19.18 12.71,19.17 12.49,19.16 12.28,19.16 12.07,19.16 11.86,19.17 11.65,19.19 11.44,19.21 11.23,19.25 11.02,19.29 10.81,19.34 10.61,19.40 10.34,19.50 9.69,19.56 9.44,19.66 8.83,19.88 8.13,20.11 7.43,20.31 5.96,17.17 5.17,17.86 4.78,17.95 4.41,18.05 4.03,18.15 3.67,18.27 3.30,18.39 2.93,18.53 2.57,18.67 2.22,18.83 1.86,18.99 1.51,19.17 1.17,19.35 0.82,19.55 0.49,19.76 0.16,19.97 -0.17,20.20 -0.49,20.44 -0.80,20.69 -1.11,20.95 -1.40,21.22 -1.71,21.53 -1.89,21.71 -2.22,22.06 -2.55,22.40 -2.86,22.75 -3.18,23.11 -3.50,23.47">
            <param key="origId" value="89_2"/>
        </lane>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="37.45" width="6.50" shape="17.37,17.02,0.06 16.92,16.83,0.05 16.57,16.69,0.05 16.21,16.56,0.04 15.85,16.44,0.04 15.49,16.33,0.03 15.13,16.23,0.03 14.76,16.14,0.02 14.40,16.06,0.02 14.03,15.99,0.01 13.66,15.94,0.01 13.34,15.90 12.98,15.86 12.63,15.84 12.28,15.84 11.92,15.84 11.57,15.87 11.21,15.90 10.86,15.95 10.51,16.02 10.17,16.10 9.83,16.19 9.49,16.30 9.12,16.44 8.52,16.68 8.34,16.75 7.80,16.95 7.21,17.15 6.62,17.32 6.03,17.46 5.54,17.47 4.94,17.58 4.33,17.66 3.72,17.73 3.10,17.76 2.48,17.78 1.86,17.77 1.24,17.74 0.63,17.68 0.02,17.61 -0.59,17.51 -1.20,17.38 -1.80,17.24 -2.39,17.08 -2.98,16.89 -3.56,16.69 -4.13,16.46 -4.70,16.21 -5.24,15.96 -5.56,15.79 -5.82,15.66 -6.34,15.37 -6.86,15.04 -7.37,14.71 -7.88,14.35 -8.36,13.97 -8.84,13.58 -9.30,13.17 -9.75,12.75 -10.18,12.30 -10.59,11.85 -10.99,11.37 -11.37,10.89 -11.73,10.39 -12.07,9.87 -12.39,9.34 -12.70,8.80 -12.98,8.25 -13.24,7.70 -13.42,7.27 -13.50,7.09 -13.70,6.54 -14.05,5.45">
            <param key="origId" value="177_2"/>
        </lane>
    </edge>
    <edge id=":53_2" function="internal">
        <lane id=":53_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="13.89" width="4.90" shape="19.20,-1.38 19.23,-1.04 19.29,-0.45 19.31,-0.18 19.34,0.24 19.36,0.68 19.40,1.08 19.44,1.48 19.48,1.88 19.54,2.29 19.60,2.69 19.67,3.09 19.74,3.49 19.83,3.89 19.92,4.29 20.03,4.69 20.14,5.09 20.26,5.48,0.01 20.39,5.88,0.01 20.53,6.27,0.01 20.69,6.68,0.02 20.77,6.89,0.02 20.95,7.30,0.02 21.13,7.70,0.03 21.33,8.10,0.03 21.53,8.49,0.04 21.74,8.88,0.04 21.95,9.27,0.05 22.18,9.65,0.05 22.42,10.03,0.06 22.66,10.41,0.06 22.92,10.78,0.06 23.18,11.14,0.07 23.50,11.56,0.07">
            <param key="origId" value="94_-2"/>
        </lane>
    </edge>
    <edge id=":53_3" function="internal">
        <lane id=":53_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="37.74" width="4.00" shape="19.20,-1.38 19.23,-1.04 19.29,-0.44 19.31,-0.16 19.33,0.23 19.34,0.85 19.33,1.48 19.30,2.11 19.24,2.74 19.15,3.37 19.05,3.99 18.92,4.61 18.77,5.22 18.59,5.82 18.40,6.42 18.18,7.01 17.94,7.59 17.68,8.17 17.39,8.73 17.10,9.26 16.94,9.53 16.78,9.79 16.63,10.03 16.30,10.52 15.94,11.03 15.55,11.52 15.15,12.00 14.73,12.47 14.29,12.92 13.84,13.35 13.37,13.76 12.88,14.16 12.39,14.54 11.88,14.90 11.36,15.25 10.82,15.57 10.27,15.87 9.72,16.16 9.15,16.42 8.58,16.66 7.99,16.88 7.43,17.08 7.18,17.15 6.80,17.27 6.24,17.41 6.72,20.52 5.98,21.11 5.66,21.17 5.39,21.22 5.12,21.27 4.84,21.33 4.56,21.40 4.29,21.46 4.01,21.53 3.73,21.61 3.44,21.70 3.16,21.79 2.88,21.89 2.59,21.99 2.31,22.11 2.03,22.23 1.74,22.36 1.46,22.50 1.18,22.65 0.91,22.82 0.63,22.99 0.35,23.19 -0.11,23.57 -0.45,23.86 -0.79,24.16 -1.12,24.46 -1.59,24.91">
            <param key="origId" value="64_-4"/>
        </lane>
    </edge>
    <edge id=":53_4" function="internal">
        <lane id=":53_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="38.46" width="6.50" shape="19.20,-1.38 19.23,-1.04 19.29,-0.44 19.31,-0.16 19.33,0.23 19.34,0.85 19.33,1.48 19.30,2.11 19.24,2.74 19.15,3.37 19.05,3.99 18.92,4.61 18.77,5.22 18.59,5.82 18.40,6.42 18.18,7.01 17.94,7.59 17.68,8.17 17.39,8.73 17.10,9.26 16.94,9.53 16.78,9.79 16.63,10.03 16.30,10.52 15.94,11.03 15.55,11.52 15.15,12.00 14.73,12.47 14.29,12.92 13.84,13.35 13.37,13.76 12.88,14.16 12.39,14.54 11.88,14.90 11.36,15.25 10.82,15.57 10.27,15.87 9.72,16.16 9.15,16.42 8.58,16.66 7.99,16.88 7.43,17.08 7.18,17.15 6.80,17.27 6.24,17.41 5.96,17.48 5.37,17.50 4.76,17.60 4.15,17.68 3.53,17.74 2.92,17.77 2.30,17.78 1.68,17.76 1.06,17.72 0.45,17.66 -0.16,17.58 -0.77,17.47 -1.38,17.34 -1.97,17.19 -2.57,17.02 -3.15,16.83 -3.73,16.62 -4.29,16.39 -4.68,16.22 -4.89,16.12 -5.39,15.88 -5.59,15.77 -5.97,15.58 -6.46,15.29 -6.71,15.14">
            <param key="origId" value="106_-4"/>
        </lane>
    </edge>
    <edge id=":53_6" function="internal">
        <lane id=":53_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.54" length="12.44" width="6.50" shape="-6.71,15.14 -7.19,14.83 -7.70,14.48 -8.19,14.11 -8.67,13.72 -9.14,13.32 -9.59,12.90 -10.03,12.46 -10.45,12.01 -10.85,11.54 -11.23,11.06 -11.60,10.56 -11.95,10.05 -12.28,9.53 -12.59,9.00 -12.88,8.45 -13.15,7.89 -13.40,7.33 -13.63,6.75 -13.82,6.20 -14.05,5.45">
            <param key="origId" value="106_-4"/>
        </lane>
    </edge>
    <edge id=":53_5" function="internal">
        <lane id=":53_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="12.24" width="6.50" shape="-11.18,17.15 -11.14,16.92 -11.09,16.51 -11.05,16.11 -11.02,15.70 -11.01,15.30 -11.02,14.90 -11.04,14.50 -11.07,14.10 -11.12,13.71 -11.18,13.32 -11.25,12.93 -11.34,12.55 -11.43,12.17 -11.54,11.79 -11.66,11.42 -11.80,11.06 -11.94,10.70 -12.10,10.32 -12.16,10.19 -13.43,7.23 -13.64,6.66 -13.83,6.12 -14.05,5.45">
            <param key="origId" value="191_-1"/>
        </lane>
    </edge>
    <edge id=":6.11_0" function="internal">
        <lane id=":6.11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="2.88" width="4.60" shape="-16.24,-18.20,0.08 -15.56,-17.68,0.08 -15.07,-17.36,0.08 -14.56,-17.07,0.08 -13.83,-16.62,0.08"/>
    </edge>
    <edge id=":7.33_0" function="internal">
        <lane id=":7.33_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.07" length="5.87" width="3.80" shape="105.89,-217.40,0.04 111.33,-215.19,0.04"/>
    </edge>
    <edge id=":8.3_0" function="internal">
        <lane id=":8.3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.50" length="3.04" width="4.50" shape="27.38,15.01,0.08 29.54,17.14,0.08"/>
    </edge>
    <edge id=":9.27_0" function="internal">
        <lane id=":9.27_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.30" width="4.00" shape="-13.96,26.39 -13.85,26.11"/>
    </edge>

    <edge id="-0" from="14.0" to="37" priority="1" type="driving" shape="-69.36,-72.68,0.08 -69.04,-72.29,0.08 -68.41,-71.52,0.08 -67.77,-70.75,0.08 -67.12,-69.99,0.08 -66.80,-69.61,0.08 -66.14,-68.86,0.08 -65.81,-68.48,0.08 -65.15,-67.73,0.08 -64.48,-66.99,0.08 -63.80,-66.25,0.08 -63.12,-65.52,0.08 -62.78,-65.16,0.08 -62.09,-64.43,0.08 -61.39,-63.71,0.08 -60.69,-63.00,0.08 -59.99,-62.29,0.08 -59.63,-61.94,0.08 -58.92,-61.24,0.08 -58.20,-60.54,0.08 -57.31,-59.69,0.08 -56.95,-59.35,0.08 -56.59,-59.00,0.08 -56.23,-58.65,0.08 -55.88,-58.30,0.08 -55.52,-57.94,0.08 -55.17,-57.59,0.08 -54.82,-57.23,0.08 -54.47,-56.87,0.08 -54.12,-56.51,0.08 -53.78,-56.15,0.08 -53.44,-55.79,0.08 -53.10,-55.42,0.08 -52.76,-55.05,0.08 -52.42,-54.68,0.08 -52.08,-54.31,0.08 -51.75,-53.94,0.08 -51.42,-53.57,0.08 -51.08,-53.19,0.08 -50.76,-52.82,0.08 -50.43,-52.44,0.08 -50.10,-52.06,0.08 -49.78,-51.68,0.08 -49.46,-51.29,0.08 -49.14,-50.91,0.08 -48.82,-50.52,0.08 -48.51,-50.14,0.08 -48.19,-49.75,0.08 -47.88,-49.36,0.08 -47.57,-48.96,0.08">
        <lane id="-0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.18" width="3.50" shape="-65.20,-75.89,0.08 -64.98,-75.62,0.08 -64.36,-74.86,0.08 -63.76,-74.13,0.08 -63.12,-73.39,0.08 -62.83,-73.05,0.08 -62.19,-72.32,0.08 -61.86,-71.94,0.08 -61.23,-71.23,0.08 -60.60,-70.53,0.08 -59.95,-69.82,0.08 -59.29,-69.11,0.08 -58.96,-68.77,0.08 -58.30,-68.06,0.08 -57.64,-67.38,0.08 -56.95,-66.69,0.08 -56.28,-66.00,0.08 -55.95,-65.69,0.08 -55.25,-64.99,0.08 -54.56,-64.32,0.08 -53.69,-63.49,0.08 -53.32,-63.14,0.08 -52.93,-62.76,0.08 -52.54,-62.39,0.08 -52.17,-62.01,0.08 -51.81,-61.65,0.08 -51.43,-61.28,0.08 -51.06,-60.89,0.08 -50.71,-60.53,0.08 -50.33,-60.14,0.08 -49.96,-59.75,0.08 -49.60,-59.37,0.08 -49.23,-58.97,0.08 -48.89,-58.60,0.08 -48.55,-58.23,0.08 -48.19,-57.83,0.08 -47.83,-57.43,0.08 -47.50,-57.07,0.08 -47.14,-56.66,0.08 -46.79,-56.26,0.08 -46.47,-55.88,0.08 -46.11,-55.47,0.08 -45.74,-55.04,0.08 -45.42,-54.65,0.08 -45.10,-54.27,0.08 -44.76,-53.84,0.08 -44.45,-53.46,0.08 -44.11,-53.05,0.08 -43.75,-52.60,0.08 -43.42,-52.18,0.08" type="driving">
            <param key="origId" value="0_-2"/>
        </lane>
        <lane id="-0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.18" width="3.50" shape="-67.91,-73.67,0.08 -67.69,-73.40,0.08 -67.06,-72.63,0.08 -66.43,-71.88,0.08 -65.79,-71.12,0.08 -65.48,-70.76,0.08 -64.82,-70.01,0.08 -64.49,-69.63,0.08 -63.84,-68.90,0.08 -63.19,-68.17,0.08 -62.52,-67.44,0.08 -61.84,-66.72,0.08 -61.51,-66.36,0.08 -60.83,-65.64,0.08 -60.14,-64.93,0.08 -59.44,-64.23,0.08 -58.75,-63.53,0.08 -58.40,-63.19,0.08 -57.70,-62.49,0.08 -56.99,-61.80,0.08 -56.10,-60.96,0.08 -55.74,-60.61,0.08 -55.37,-60.25,0.08 -55.00,-59.90,0.08 -54.64,-59.54,0.08 -54.28,-59.18,0.08 -53.92,-58.82,0.08 -53.57,-58.45,0.08 -53.22,-58.09,0.08 -52.86,-57.72,0.08 -52.51,-57.35,0.08 -52.16,-56.98,0.08 -51.81,-56.60,0.08 -51.47,-56.23,0.08 -51.13,-55.86,0.08 -50.78,-55.48,0.08 -50.44,-55.10,0.08 -50.11,-54.74,0.08 -49.77,-54.35,0.08 -49.44,-53.97,0.08 -49.11,-53.59,0.08 -48.77,-53.20,0.08 -48.43,-52.80,0.08 -48.11,-52.41,0.08 -47.79,-52.03,0.08 -47.47,-51.63,0.08 -47.16,-51.25,0.08 -46.83,-50.85,0.08 -46.50,-50.44,0.08 -46.19,-50.03,0.08" type="driving">
            <param key="origId" value="0_-1"/>
        </lane>
    </edge>
    <edge id="-1" from="3.1" to="46" priority="1" type="driving" shape="37.97,29.13,0.08 38.30,29.51,0.08 38.62,29.89,0.08 38.95,30.27,0.08 39.27,30.65,0.08 39.59,31.04,0.08 39.90,31.43,0.08 40.22,31.81,0.08 40.53,32.21,0.08 40.84,32.60,0.08 41.14,32.99,0.08 41.45,33.39,0.08 41.75,33.79,0.08 43.47,36.07,0.08 44.07,36.87,0.08 44.38,37.26,0.08 44.99,38.05,0.08 45.30,38.45,0.08 45.75,39.02,0.08">
        <lane id="-1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="12.43" width="4.50" shape="39.76,27.77,0.08 40.01,28.05,0.08 40.33,28.43,0.08 40.66,28.81,0.08 41.00,29.21,0.08 41.34,29.63,0.08 41.64,30.01,0.08 41.97,30.40,0.08 42.30,30.82,0.08 42.61,31.21,0.08 42.92,31.61,0.08 43.24,32.03,0.08 43.55,32.44,0.08 45.27,34.72,0.08 45.86,35.50,0.08 46.15,35.88,0.08 46.77,36.67,0.08 47.07,37.06,0.08 47.45,37.54,0.08" type="driving">
            <param key="origId" value="1_-1"/>
        </lane>
    </edge>
    <edge id="-10" from="37" to="212" priority="1" type="driving" shape="-44.99,-45.57,0.08 -43.96,-44.21,0.08 -43.05,-43.02,0.08 -42.44,-42.23,0.08 -40.22,-39.33,0.08 -39.60,-38.54,0.08 -38.99,-37.76,0.08 -38.37,-36.97,0.08 -38.05,-36.58,0.08 -37.43,-35.80,0.08 -37.11,-35.41,0.08 -36.48,-34.64,0.08 -36.16,-34.25,0.08 -35.62,-33.61,0.08">
        <lane id="-10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.01" width="3.50" shape="-40.80,-48.74,0.08 -39.78,-47.39,0.08 -38.89,-46.22,0.08 -38.27,-45.42,0.08 -36.06,-42.53,0.08 -35.47,-41.78,0.08 -34.86,-41.00,0.08 -34.26,-40.24,0.08 -33.96,-39.87,0.08 -33.34,-39.09,0.08 -33.05,-38.74,0.08 -32.42,-37.97,0.08 -32.13,-37.61,0.08 -31.61,-37.00,0.08" type="driving">
            <param key="origId" value="10_-2"/>
        </lane>
        <lane id="-10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.01" width="3.50" shape="-43.59,-46.63,0.08 -42.57,-45.27,0.08 -41.66,-44.09,0.08 -41.05,-43.29,0.08 -38.83,-40.40,0.08 -38.22,-39.62,0.08 -37.61,-38.84,0.08 -37.00,-38.06,0.08 -36.69,-37.68,0.08 -36.07,-36.90,0.08 -35.76,-36.52,0.08 -35.13,-35.75,0.08 -34.82,-35.37,0.08 -34.28,-34.74,0.08" type="driving">
            <param key="origId" value="10_-1"/>
        </lane>
    </edge>
    <edge id="-11" from="6.11" to="246" priority="1" type="driving" shape="-16.31,-15.58,0.08 -16.12,-15.43,0.08 -15.71,-15.13,0.08 -15.31,-14.84,0.08 -14.89,-14.56,0.08 -14.47,-14.30,0.08 -14.23,-14.15,0.08">
        <lane id="-11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="2.57" width="4.60" shape="-13.83,-16.62,0.08 -13.65,-16.50,0.08 -13.26,-16.25,0.08 -11.66,-15.25,0.08" type="driving">
            <param key="origId" value="11_-1"/>
        </lane>
    </edge>
    <edge id="-12" from="46" to="25.12" priority="1" type="driving" shape="48.40,42.29,0.08 49.03,43.07,0.08 49.97,44.23,0.08 50.59,45.01,0.08 51.84,46.58,0.08 53.22,48.32,0.08 53.53,48.72,0.08 54.15,49.50,0.08 54.76,50.29,0.08 55.37,51.09,0.08 55.68,51.48,0.08 56.28,52.28,0.08 56.88,53.08,0.08 57.18,53.48,0.08 57.78,54.28,0.08 58.08,54.68,0.08 58.69,55.52,0.08">
        <lane id="-12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.43" width="4.98" shape="50.34,40.72,0.08 50.97,41.50,0.08 51.91,42.67,0.08 52.54,43.46,0.08 53.79,45.03,0.08 55.17,46.78,0.08 55.49,47.18,0.08 56.11,47.96,0.08 56.74,48.77,0.08 57.34,49.57,0.08 57.66,49.97,0.08 58.27,50.79,0.08 58.87,51.59,0.08 59.17,51.99,0.08 59.77,52.79,0.08 59.84,52.88,0.08" type="driving">
            <param key="origId" value="12_-1"/>
        </lane>
    </edge>
    <edge id="-13" from="25.13" to="13.end" priority="1" type="driving">
        <lane id="-13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.90" width="4.47" shape="159.05,191.70,0.08 165.03,201.98,0.08" type="driving">
            <param key="origId" value="13_-1"/>
        </lane>
    </edge>
    <edge id="-14" from="14.0" to="23.14" priority="1" type="driving" shape="-69.36,-72.68,0.08 -70.51,-74.10,0.08 -71.14,-74.87,0.08 -71.77,-75.65,0.08 -72.41,-76.42,0.08 -73.36,-77.58,0.08 -74.64,-79.11,0.08 -75.61,-80.26,0.08 -76.25,-81.03,0.08 -77.79,-82.85,0.08 -78.44,-83.61,0.08 -79.09,-84.37,0.08 -80.07,-85.50,0.08 -81.05,-86.64,0.08 -81.71,-87.39,0.08 -82.69,-88.52,0.08 -83.35,-89.27,0.08 -84.68,-90.77,0.08 -294.90,-327.06,0.08">
        <lane id="-14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.74" width="3.50" shape="-70.82,-71.70,0.08 -71.87,-73.00,0.08 -72.50,-73.77,0.08 -73.12,-74.54,0.08 -73.76,-75.31,0.08 -74.71,-76.46,0.08 -75.98,-77.98,0.08 -76.95,-79.14,0.08 -77.59,-79.90,0.08 -79.12,-81.72,0.08 -79.77,-82.47,0.08 -80.42,-83.23,0.08 -81.39,-84.36,0.08 -82.37,-85.49,0.08 -83.03,-86.24,0.08 -84.01,-87.37,0.08 -84.66,-88.11,0.08 -85.99,-89.61,0.08 -296.21,-325.90,0.08" type="driving">
            <param key="origId" value="14_-1"/>
        </lane>
    </edge>
    <edge id="-15" from="237" to="193" priority="1" type="driving" shape="27.47,-50.64,0.04 29.53,-54.97,0.04 30.18,-56.32,0.04 30.83,-57.67,0.04 31.27,-58.57,0.04 31.71,-59.47,0.04 32.59,-61.26,0.04 33.04,-62.16,0.04 35.66,-67.41,0.04">
        <lane id="-15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="18.73" width="4.00" shape="25.67,-51.50,0.04 27.73,-55.83,0.04 28.38,-57.19,0.04 29.03,-58.54,0.04 29.48,-59.45,0.04 29.92,-60.35,0.04 30.80,-62.15,0.04 31.25,-63.05,0.04 33.88,-68.32,0.04" type="driving">
            <param key="origId" value="15_-1"/>
        </lane>
    </edge>
    <edge id="-16" from="2.16" to="226" priority="1" type="driving" shape="-161.12,290.18 -39.34,80.51 -38.84,79.64 -38.33,78.78 -37.82,77.92 -37.05,76.64 -36.53,75.78 -36.01,74.92 -35.49,74.07 -34.97,73.22 -34.18,71.94 -33.02,70.10 -32.76,69.68 -32.23,68.82 -31.97,68.40 -31.45,67.54 -31.19,67.11 -30.68,66.25 -30.18,65.39 -29.68,64.53 -29.43,64.09 -28.96,63.27">
        <lane id="-16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="262.44" width="3.50" shape="-162.56,289.17 -40.85,79.63 -40.35,78.76 -39.84,77.89 -39.32,77.02 -38.55,75.74 -38.03,74.87 -37.51,74.01 -36.98,73.16 -36.46,72.30 -35.66,71.01 -34.50,69.17 -34.25,68.76 -33.72,67.90 -33.46,67.49 -32.95,66.63 -32.69,66.21 -32.19,65.36 -31.69,64.51 -31.20,63.66 -30.95,63.22 -30.48,62.40" type="driving">
            <param key="origId" value="16_-1"/>
        </lane>
    </edge>
    <edge id="-18" from="36.18" to="30.18" priority="1" type="driving" shape="-4.42,-23.72,0.08 -3.93,-23.80,0.08 -3.43,-23.88,0.08 -2.94,-23.98,0.08 -2.45,-24.08,0.08 -1.97,-24.20,0.08 -1.48,-24.32,0.08 -1.00,-24.45,0.08 -0.52,-24.59,0.08 -0.04,-24.74,0.08 0.43,-24.89,0.08 0.91,-25.06,0.08 1.38,-25.23,0.08 2.27,-25.58,0.08 2.73,-25.76,0.08 3.19,-25.95,0.08 3.66,-26.13,0.08 4.12,-26.33,0.08 4.58,-26.52,0.08 5.04,-26.72,0.08 5.50,-26.91,0.08 5.96,-27.12,0.08 6.41,-27.32,0.08 6.87,-27.52,0.08 7.32,-27.73,0.08 7.88,-27.99,0.08">
        <lane id="-18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.36" width="5.31" shape="-3.46,-26.58,0.08 -3.04,-26.67,0.08 -2.61,-26.78,0.08 -2.14,-26.89,0.08 -1.72,-27.01,0.08 -1.29,-27.13,0.08 -0.84,-27.27,0.08 -0.42,-27.41,0.08 0.02,-27.56,0.08 0.43,-27.71,0.08 1.30,-28.05,0.08 1.74,-28.22,0.08 2.21,-28.42,0.08 2.66,-28.59,0.08 3.08,-28.77,0.08 3.54,-28.96,0.08 4.00,-29.16,0.08 4.44,-29.35,0.08 4.87,-29.54,0.08 5.33,-29.75,0.08" type="driving">
            <param key="origId" value="18_-1"/>
        </lane>
    </edge>
    <edge id="-2" from="2.begin" to="2.16" priority="1" type="driving" shape="-172.07,307.80 -163.86,294.72 -163.59,294.30 -163.07,293.45 -162.81,293.02 -162.29,292.16 -162.03,291.74 -161.53,290.87 -161.12,290.18">
        <lane id="-2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.56" width="3.50" shape="-173.55,306.87 -165.34,293.79 -165.08,293.38 -164.56,292.54 -164.31,292.11 -163.78,291.25 -163.54,290.85 -163.04,289.99 -162.70,289.41" type="driving">
            <param key="origId" value="2_-1"/>
        </lane>
    </edge>
    <edge id="-20" from="31.20" to="246" priority="1" type="driving" shape="-11.06,4.03 -11.16,3.55 -11.25,3.04 -11.32,2.55 -11.34,2.35">
        <lane id="-20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.20" width="6.50" shape="-14.34,4.40 -14.37,4.20" type="driving">
            <param key="origId" value="20_-4"/>
        </lane>
    </edge>
    <edge id="-21" from="193" to="24.21" priority="1" type="driving" shape="35.66,-67.41,0.04 34.90,-65.91,0.04 34.24,-64.56,0.04 33.80,-63.67,0.04 32.92,-61.87,0.04 32.49,-60.97,0.04 31.62,-59.16,0.04 31.19,-58.26,0.04 30.55,-56.91,0.04 29.70,-55.10,0.04 29.28,-54.19,0.04 28.44,-52.37,0.04 28.02,-51.46,0.04 27.61,-50.55,0.04 23.76,-42.08,0.04 23.34,-41.17,0.04 22.53,-39.34,0.04 22.12,-38.43,0.04 21.51,-37.06,0.04 21.01,-35.91,0.04">
        <lane id="-21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="34.63" width="4.00" shape="37.44,-66.51,0.04 36.69,-65.02,0.04 36.04,-63.68,0.04 35.60,-62.79,0.04 34.72,-61.00,0.04 34.29,-60.10,0.04 33.42,-58.29,0.04 33.00,-57.40,0.04 32.36,-56.06,0.04 31.51,-54.25,0.04 31.10,-53.35,0.04 30.26,-51.53,0.04 29.84,-50.63,0.04 29.43,-49.72,0.04 25.58,-41.25,0.04 25.16,-40.35,0.04 24.36,-38.53,0.04 23.95,-37.61,0.04 23.34,-36.25,0.04 22.84,-35.11,0.04" type="driving">
            <param key="origId" value="21_-1"/>
        </lane>
    </edge>
    <edge id="-23" from="23.14" to="23.end" priority="1" type="driving">
        <lane id="-23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-296.31,-326.01,0.08 -299.95,-330.10,0.08" type="driving">
            <param key="origId" value="23_-1"/>
        </lane>
    </edge>
    <edge id="-24" from="24.21" to="29.24" priority="1" type="driving" shape="21.01,-35.90,0.04 20.61,-34.98,0.04 20.21,-34.06,0.04 19.56,-32.56,0.04 16.51,-25.41,0.04">
        <lane id="-24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.25" width="4.00" shape="22.84,-35.10,0.04 22.44,-34.18,0.04 22.04,-33.26,0.04 21.40,-31.77,0.04 18.41,-24.76,0.04" type="driving">
            <param key="origId" value="24_-1"/>
        </lane>
    </edge>
    <edge id="-25" from="25.12" to="25.13" priority="1" type="driving" shape="58.69,55.52,0.08 94.29,104.14,0.08 95.18,105.34,0.08 95.78,106.15,0.08 96.97,107.75,0.08 97.87,108.95,0.08 98.47,109.75,0.08 99.38,110.95,0.08 99.99,111.74,0.08 100.59,112.54,0.08 101.81,114.12,0.08 102.73,115.31,0.08 119.18,136.44,0.08 120.40,138.02,0.08 121.32,139.21,0.08 121.92,140.01,0.08 122.53,140.81,0.08 123.43,142.00,0.08 124.04,142.80,0.08 124.64,143.60,0.08 125.53,144.80,0.08 126.42,146.01,0.08 127.02,146.81,0.08 127.91,148.02,0.08 128.79,149.23,0.08 129.38,150.04,0.08 129.96,150.86,0.08 130.54,151.67,0.08 131.71,153.29,0.08 132.57,154.52,0.08 133.15,155.34,0.08 134.01,156.56,0.08 134.87,157.79,0.08 135.44,158.62,0.08 136.01,159.44,0.08 136.57,160.26,0.08 137.42,161.50,0.08 137.98,162.33,0.08 138.54,163.16,0.08 139.10,163.99,0.08 140.22,165.65,0.08 140.77,166.48,0.08 141.32,167.31,0.08 141.87,168.15,0.08 142.42,168.98,0.08 142.97,169.82,0.08 143.79,171.08,0.08 144.33,171.92,0.08 145.41,173.60,0.08 146.22,174.86,0.08 146.75,175.71,0.08 147.82,177.40,0.08 148.35,178.25,0.08 148.88,179.10,0.08 149.41,179.95,0.08 149.93,180.80,0.08 150.46,181.65,0.08 151.50,183.36,0.08 152.28,184.64,0.08 153.31,186.35,0.08 154.07,187.64,0.08 154.58,188.50,0.08 155.09,189.36,0.08 155.85,190.66,0.08 157.04,192.69,0.08">
        <lane id="-25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.47" width="4.47" shape="61.38,55.41,0.08 96.09,102.82,0.08 96.97,104.01,0.08 97.57,104.82,0.08 98.76,106.41,0.08 99.66,107.61,0.08 100.25,108.40,0.08 101.15,109.59,0.08 101.77,110.39,0.08 102.36,111.18,0.08 103.58,112.75,0.08 104.49,113.94,0.08 120.94,135.07,0.08 122.17,136.65,0.08 123.09,137.85,0.08 123.70,138.66,0.08 124.31,139.46,0.08 125.21,140.65,0.08 125.82,141.45,0.08 126.43,142.27,0.08 127.33,143.47,0.08 128.21,144.68,0.08 128.81,145.48,0.08 129.71,146.70,0.08 130.60,147.92,0.08 131.19,148.74,0.08 131.78,149.57,0.08 132.35,150.36,0.08 133.53,151.99,0.08 134.40,153.24,0.08 134.97,154.05,0.08 135.84,155.28,0.08 136.70,156.52,0.08 137.28,157.35,0.08 137.85,158.17,0.08 138.41,159.00,0.08 139.27,160.24,0.08 139.83,161.08,0.08 140.39,161.91,0.08 140.95,162.74,0.08 142.07,164.41,0.08 142.63,165.25,0.08 143.19,166.08,0.08 143.74,166.92,0.08 144.29,167.75,0.08 144.84,168.60,0.08 145.66,169.87,0.08 146.21,170.71,0.08 147.29,172.39,0.08 148.11,173.66,0.08 148.64,174.52,0.08 149.71,176.21,0.08 150.25,177.07,0.08 150.78,177.92,0.08 151.31,178.78,0.08 151.83,179.63,0.08 152.36,180.48,0.08 153.41,182.20,0.08 154.19,183.48,0.08 155.23,185.21,0.08 155.99,186.50,0.08 156.50,187.36,0.08 157.02,188.23,0.08 157.78,189.53,0.08 158.89,191.43,0.08" type="driving">
            <param key="origId" value="25_-1"/>
        </lane>
    </edge>
    <edge id="-27" from="226" to="9.27" priority="1" type="driving" shape="-15.43,34.93 -15.03,34.01 -14.63,33.10 -14.24,32.18 -12.06,27.02">
        <lane id="-27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.42" width="4.00" shape="-17.26,34.13 -16.86,33.21 -16.47,32.31 -16.08,31.40 -13.96,26.39" type="driving">
            <param key="origId" value="27_-1"/>
        </lane>
    </edge>
    <edge id="-28" from="35.28" to="237" priority="1" type="driving" shape="14.37,-26.06,0.04 14.85,-26.94,0.04">
        <lane id="-28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.23" width="4.30" shape="12.56,-27.23,0.04 12.67,-27.44,0.04" type="driving">
            <param key="origId" value="28_-1"/>
        </lane>
    </edge>
    <edge id="-29" from="29.24" to="246" priority="1" type="driving" shape="16.50,-25.39,0.04 16.31,-24.93,0.04 16.11,-24.47,0.04 15.92,-24.01,0.04 15.74,-23.55,0.04 15.55,-23.08,0.04 15.36,-22.62,0.04 15.18,-22.15,0.04 15.00,-21.68,0.04 14.82,-21.22,0.04 14.65,-20.75,0.04 14.47,-20.28,0.04 14.30,-19.81,0.04 14.13,-19.34,0.04 13.97,-18.87,0.04 13.80,-18.40,0.03">
        <lane id="-29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.73" width="4.00" shape="18.29,-24.49,0.04 18.15,-24.15,0.04 17.95,-23.69,0.04 17.78,-23.26,0.04 17.60,-22.81,0.04 17.40,-22.32,0.04 17.22,-21.88,0.04 17.05,-21.43,0.04 16.87,-20.96,0.04 16.69,-20.52,0.04 16.52,-20.05,0.04 16.34,-19.58,0.04 16.18,-19.13,0.04 16.02,-18.68,0.04 15.86,-18.21,0.04 15.18,-16.34,0.00" type="driving">
            <param key="origId" value="29_-1"/>
        </lane>
    </edge>
    <edge id="-30" from="30.18" to="237" priority="1" type="driving" shape="7.88,-27.99,0.08 8.81,-28.43,0.08 9.27,-28.65,0.08 9.71,-28.87,0.08 9.84,-28.94,0.08">
        <lane id="-30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.61" width="4.96" shape="8.17,-30.87,0.08 8.72,-31.15,0.08" type="driving">
            <param key="origId" value="30_-1"/>
        </lane>
    </edge>
    <edge id="-31" from="53" to="31.20" priority="1" type="driving" shape="-10.80,5.00 -10.94,4.51 -11.06,4.03">
        <lane id="-31_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.11" width="6.50" shape="-14.05,5.45 -14.08,5.35" type="driving">
            <param key="origId" value="31_-4"/>
        </lane>
    </edge>
    <edge id="-32" from="246" to="32.17" priority="1" type="driving" shape="-15.79,-12.57,0.06 -16.12,-12.95,0.07 -16.46,-13.32,0.07 -16.80,-13.68,0.07 -17.16,-14.03,0.07 -18.67,-15.45,0.08 -20.84,-17.51,0.08">
        <lane id="-32_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="5.35" width="4.80" shape="-17.59,-10.99,0.06 -17.91,-11.35,0.07 -18.22,-11.68,0.07 -18.51,-12.00,0.07 -18.81,-12.29,0.07 -20.32,-13.71,0.08 -21.40,-14.74,0.08" type="driving">
            <param key="origId" value="32_-2"/>
        </lane>
    </edge>
    <edge id="-33" from="193" to="7.33" priority="1" type="driving" shape="106.81,-214.86,0.04 107.68,-216.73,0.04">
        <lane id="-33_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="1.91" width="3.80" shape="105.09,-215.66,0.04 105.89,-217.40,0.04" type="driving">
            <param key="origId" value="33_-1"/>
        </lane>
    </edge>
    <edge id="-34" from="246" to="4.34" priority="1" type="driving" shape="15.14,-3.07 15.28,-2.58 15.40,-2.10">
        <lane id="-34_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.14" width="7.19" shape="18.54,-4.25 18.58,-4.12" type="driving">
            <param key="origId" value="34_-4"/>
        </lane>
    </edge>
    <edge id="-36" from="212" to="36.18" priority="1" type="driving" shape="-15.25,-23.20,0.08 -14.76,-23.12,0.08 -14.27,-23.04,0.08 -13.77,-22.98,0.08 -13.27,-22.93,0.08 -12.77,-22.89,0.08 -12.27,-22.87,0.08 -11.77,-22.86,0.08 -11.27,-22.86,0.08 -10.78,-22.88,0.08 -10.28,-22.91,0.08 -9.78,-22.95,0.08 -9.28,-23.01,0.08 -8.82,-23.07,0.08 -4.42,-23.72,0.08">
        <lane id="-36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.56" width="5.43" shape="-14.81,-25.88,0.08 -14.32,-25.80,0.08 -13.89,-25.73,0.08 -13.47,-25.68,0.08 -13.03,-25.64,0.08 -12.61,-25.60,0.08 -12.19,-25.59,0.08 -11.74,-25.58,0.08 -11.32,-25.58,0.08 -10.92,-25.59,0.08 -10.47,-25.62,0.08 -10.05,-25.65,0.08 -9.62,-25.71,0.08 -9.21,-25.76,0.08 -6.32,-26.19,0.08" type="driving">
            <param key="origId" value="36_-1"/>
        </lane>
    </edge>
    <edge id="-4" from="4.34" to="53" priority="1" type="driving" shape="15.40,-2.09 15.51,-1.60 15.59,-1.11">
        <lane id="-4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="0.20" width="7.20" shape="19.16,-1.57 19.20,-1.38" type="driving">
            <param key="origId" value="4_-4"/>
        </lane>
    </edge>
    <edge id="-6" from="212" to="6.11" priority="1" type="driving" shape="-19.06,-17.87,0.08 -17.82,-16.80,0.08 -17.43,-16.48,0.08 -17.05,-16.16,0.08 -16.66,-15.85,0.08 -16.31,-15.58,0.08">
        <lane id="-6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="1.92" width="4.17" shape="-17.70,-19.45,0.08 -16.47,-18.39,0.08 -16.24,-18.20,0.08" type="driving">
            <param key="origId" value="6_-1"/>
        </lane>
    </edge>
    <edge id="-7" from="7.33" to="193" priority="1" type="driving" shape="107.68,-216.73,0.04 124.34,-252.41,0.04 124.62,-252.82,0.04 125.02,-253.12,0.04 125.49,-253.27,0.04 125.99,-253.26,0.04 126.37,-253.13,0.04 126.78,-252.84,0.04 127.07,-252.44,0.04 127.21,-251.96,0.04 127.20,-251.47,0.04 127.07,-251.08,0.04 108.61,-213.99,0.04">
        <lane id="-7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="2.16" width="3.80" shape="111.33,-215.19,0.04 110.37,-213.26,0.04" type="driving">
            <param key="origId" value="7_-1"/>
        </lane>
    </edge>
    <edge id="-8" from="53" to="8.3" priority="1" type="driving" shape="21.75,13.27,0.07 22.10,13.63,0.07 22.45,13.98,0.08 22.82,14.32,0.08 23.19,14.65,0.08 23.38,14.82,0.08 24.80,16.03,0.08 26.92,17.85,0.08">
        <lane id="-8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="5.19" width="4.90" shape="23.51,11.56,0.07 23.85,11.91,0.07 24.15,12.21,0.08 24.47,12.50,0.08 24.82,12.82,0.08 24.98,12.96,0.08 26.39,14.17,0.08 27.38,15.01,0.08" type="driving">
            <param key="origId" value="8_-2"/>
        </lane>
    </edge>
    <edge id="-9" from="9.27" to="53" priority="1" type="driving" shape="-12.06,27.02 -11.87,26.56 -11.68,26.10 -11.49,25.64 -11.30,25.17 -11.12,24.71 -10.94,24.24 -10.76,23.77 -10.59,23.31 -10.41,22.84 -10.24,22.37 -10.08,21.90 -9.91,21.42 -9.75,20.95 -9.59,20.48 -9.44,20.01">
        <lane id="-9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.36" width="4.00" shape="-13.85,26.11 -13.72,25.80 -13.53,25.34 -13.34,24.88 -13.16,24.43 -12.99,23.99 -12.81,23.52 -12.63,23.07 -12.46,22.61 -12.28,22.14 -12.13,21.71 -11.97,21.24 -11.80,20.76 -11.64,20.31 -11.49,19.85 -10.68,17.31" type="driving">
            <param key="origId" value="9_-1"/>
        </lane>
    </edge>
    <edge id="0" from="37" to="14.0" priority="1" type="driving" shape="-47.57,-48.96,0.08 -47.88,-49.36,0.08 -48.19,-49.75,0.08 -48.51,-50.14,0.08 -48.82,-50.52,0.08 -49.14,-50.91,0.08 -49.46,-51.29,0.08 -49.78,-51.68,0.08 -50.10,-52.06,0.08 -50.43,-52.44,0.08 -50.76,-52.82,0.08 -51.08,-53.19,0.08 -51.42,-53.57,0.08 -51.75,-53.94,0.08 -52.08,-54.31,0.08 -52.42,-54.68,0.08 -52.76,-55.05,0.08 -53.10,-55.42,0.08 -53.44,-55.79,0.08 -53.78,-56.15,0.08 -54.12,-56.51,0.08 -54.47,-56.87,0.08 -54.82,-57.23,0.08 -55.17,-57.59,0.08 -55.52,-57.94,0.08 -55.88,-58.30,0.08 -56.23,-58.65,0.08 -56.59,-59.00,0.08 -56.95,-59.35,0.08 -57.31,-59.69,0.08 -58.20,-60.54,0.08 -58.92,-61.24,0.08 -59.63,-61.94,0.08 -59.99,-62.29,0.08 -60.69,-63.00,0.08 -61.39,-63.71,0.08 -62.09,-64.43,0.08 -62.78,-65.16,0.08 -63.12,-65.52,0.08 -63.80,-66.25,0.08 -64.48,-66.99,0.08 -65.15,-67.73,0.08 -65.81,-68.48,0.08 -66.14,-68.86,0.08 -66.80,-69.61,0.08 -67.12,-69.99,0.08 -67.77,-70.75,0.08 -68.41,-71.52,0.08 -69.04,-72.29,0.08 -69.36,-72.68,0.08">
        <lane id="0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="32.03" width="3.50" shape="-48.95,-47.89,0.08 -49.26,-48.28,0.08 -49.55,-48.65,0.08 -49.86,-49.03,0.08 -50.17,-49.41,0.08 -50.49,-49.79,0.08 -50.81,-50.17,0.08 -51.13,-50.56,0.08 -51.43,-50.92,0.08 -51.75,-51.29,0.08 -52.08,-51.67,0.08 -52.39,-52.03,0.08 -52.73,-52.40,0.08 -53.06,-52.78,0.08 -53.38,-53.14,0.08 -53.71,-53.50,0.08 -54.05,-53.87,0.08 -54.39,-54.24,0.08 -54.72,-54.60,0.08 -55.05,-54.95,0.08 -55.38,-55.30,0.08 -55.72,-55.65,0.08 -56.07,-56.01,0.08 -56.42,-56.36,0.08 -56.76,-56.70,0.08 -57.12,-57.06,0.08 -57.46,-57.40,0.08 -57.81,-57.75,0.08 -58.16,-58.09,0.08 -58.52,-58.42,0.08 -59.41,-59.28,0.08 -60.14,-59.99,0.08 -60.86,-60.69,0.08 -61.23,-61.05,0.08 -61.94,-61.77,0.08 -62.64,-62.49,0.08 -63.35,-63.22,0.08 -64.05,-63.96,0.08 -64.40,-64.32,0.08 -65.08,-65.06,0.08 -65.77,-65.81,0.08 -66.46,-66.56,0.08 -67.13,-67.33,0.08 -67.46,-67.71,0.08 -68.12,-68.46,0.08 -68.45,-68.86,0.08 -69.11,-69.62,0.08 -69.76,-70.41,0.08 -70.39,-71.18,0.08 -70.61,-71.45,0.08" type="driving">
            <param key="origId" value="0_1"/>
        </lane>
    </edge>
    <edge id="12" from="25.12" to="46" priority="1" type="driving" shape="58.69,55.52,0.08 58.08,54.68,0.08 57.78,54.28,0.08 57.18,53.48,0.08 56.88,53.08,0.08 56.28,52.28,0.08 55.68,51.48,0.08 55.37,51.09,0.08 54.76,50.29,0.08 54.15,49.50,0.08 53.53,48.72,0.08 53.22,48.32,0.08 51.84,46.58,0.08 50.59,45.01,0.08 49.97,44.23,0.08 49.03,43.07,0.08 48.40,42.29,0.08">
        <lane id="12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.27" width="4.00" shape="56.25,55.57,0.08 56.18,55.48,0.08 55.58,54.68,0.08 55.28,54.28,0.08 54.68,53.48,0.08 54.09,52.70,0.08 53.79,52.31,0.08 53.17,51.51,0.08 52.57,50.73,0.08 51.96,49.96,0.08 51.65,49.56,0.08 50.27,47.83,0.08 49.02,46.26,0.08 48.41,45.48,0.08 47.47,44.33,0.08 46.84,43.55,0.08" type="driving">
            <param key="origId" value="12_1"/>
        </lane>
    </edge>
    <edge id="13" from="13.end" to="25.13" priority="1" type="driving">
        <lane id="13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.90" width="4.12" shape="161.32,204.14,0.08 155.34,193.85,0.08" type="driving">
            <param key="origId" value="13_1"/>
        </lane>
    </edge>
    <edge id="14" from="23.14" to="14.0" priority="1" type="driving" shape="-294.90,-327.06,0.08 -84.68,-90.77,0.08 -83.35,-89.27,0.08 -82.69,-88.52,0.08 -81.71,-87.39,0.08 -81.05,-86.64,0.08 -80.07,-85.50,0.08 -79.09,-84.37,0.08 -78.44,-83.61,0.08 -77.79,-82.85,0.08 -76.25,-81.03,0.08 -75.61,-80.26,0.08 -74.64,-79.11,0.08 -73.36,-77.58,0.08 -72.41,-76.42,0.08 -71.77,-75.65,0.08 -71.14,-74.87,0.08 -70.51,-74.10,0.08 -69.36,-72.68,0.08">
        <lane id="14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.98" width="3.50" shape="-290.98,-330.55,0.08 -80.76,-94.26,0.08 -79.42,-92.75,0.08 -78.73,-91.97,0.08 -77.75,-90.84,0.08 -77.08,-90.08,0.08 -76.10,-88.93,0.08 -75.11,-87.80,0.08 -74.45,-87.02,0.08 -73.79,-86.25,0.08 -72.23,-84.41,0.08 -71.59,-83.63,0.08 -70.62,-82.49,0.08 -69.32,-80.93,0.08 -68.36,-79.76,0.08 -67.71,-78.98,0.08 -67.07,-78.18,0.08 -66.44,-77.41,0.08 -65.38,-76.10,0.08" type="driving">
            <param key="origId" value="14_2"/>
        </lane>
        <lane id="14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.98" width="3.50" shape="-293.59,-328.22,0.08 -83.37,-91.93,0.08 -82.04,-90.43,0.08 -81.37,-89.67,0.08 -80.39,-88.54,0.08 -79.73,-87.79,0.08 -78.75,-86.64,0.08 -77.76,-85.51,0.08 -77.11,-84.75,0.08 -76.46,-83.98,0.08 -74.91,-82.16,0.08 -74.27,-81.38,0.08 -73.30,-80.24,0.08 -72.01,-78.70,0.08 -71.06,-77.53,0.08 -70.42,-76.76,0.08 -69.78,-75.97,0.08 -69.15,-75.20,0.08 -68.10,-73.90,0.08" type="driving">
            <param key="origId" value="14_1"/>
        </lane>
    </edge>
    <edge id="16" from="226" to="2.16" priority="1" type="driving" shape="-28.96,63.27 -29.43,64.09 -29.68,64.53 -30.18,65.39 -30.68,66.25 -31.19,67.11 -31.45,67.54 -31.97,68.40 -32.23,68.82 -32.76,69.68 -33.02,70.10 -34.18,71.94 -34.97,73.22 -35.49,74.07 -36.01,74.92 -36.53,75.78 -37.05,76.64 -37.82,77.92 -38.33,78.78 -38.84,79.64 -39.34,80.51 -161.12,290.18">
        <lane id="16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="262.46" width="3.50" shape="-27.44,64.14 -27.91,64.96 -28.16,65.40 -28.67,66.27 -29.17,67.14 -29.69,68.01 -29.95,68.45 -30.48,69.31 -30.74,69.74 -31.27,70.60 -31.54,71.03 -32.70,72.87 -33.48,74.14 -34.00,74.98 -34.51,75.83 -35.03,76.69 -35.55,77.54 -36.32,78.82 -36.82,79.67 -37.33,80.52 -37.82,81.39 -159.53,290.93" type="driving">
            <param key="origId" value="16_1"/>
        </lane>
    </edge>
    <edge id="17" from="32.17" to="37" priority="1" type="driving" shape="-20.84,-17.51,0.08 -25.50,-21.92,0.08 -25.86,-22.27,0.08 -26.22,-22.62,0.08 -26.57,-22.97,0.08 -26.93,-23.32,0.08 -27.28,-23.67,0.08 -27.63,-24.03,0.08 -27.98,-24.39,0.08 -28.33,-24.75,0.08 -28.67,-25.11,0.08 -29.02,-25.47,0.08 -29.36,-25.84,0.08 -29.70,-26.21,0.08 -30.04,-26.58,0.08 -30.37,-26.95,0.08 -30.70,-27.32,0.08 -31.04,-27.69,0.08 -31.36,-28.07,0.08 -31.69,-28.45,0.08 -32.02,-28.83,0.08 -32.34,-29.21,0.08 -33.00,-30.00,0.08 -33.64,-30.77,0.08 -33.96,-31.15,0.08 -34.59,-31.93,0.08 -35.22,-32.71,0.08 -35.84,-33.49,0.08 -36.46,-34.28,0.08 -36.77,-34.67,0.08 -37.38,-35.46,0.08 -37.68,-35.86,0.08 -38.29,-36.66,0.08 -41.63,-41.12,0.08 -44.99,-45.57,0.08">
        <lane id="17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="35.95" width="4.19" shape="-23.37,-17.02,0.08 -26.94,-20.40,0.08 -27.32,-20.77,0.08 -27.69,-21.13,0.08 -28.04,-21.48,0.08 -28.40,-21.83,0.08 -28.77,-22.20,0.08 -29.13,-22.57,0.08 -29.48,-22.93,0.08 -29.84,-23.30,0.08 -30.18,-23.66,0.08 -30.54,-24.03,0.08 -30.90,-24.42,0.08 -31.24,-24.79,0.08 -31.59,-25.17,0.08 -31.93,-25.56,0.08 -32.25,-25.91,0.08 -32.61,-26.31,0.08 -32.95,-26.71,0.08 -33.27,-27.08,0.08 -33.61,-27.47,0.08 -33.95,-27.86,0.08 -34.61,-28.66,0.08 -35.25,-29.43,0.08 -35.58,-29.82,0.08 -36.22,-30.61,0.08 -36.86,-31.40,0.08 -37.48,-32.19,0.08 -38.11,-32.98,0.08 -38.42,-33.38,0.08 -39.04,-34.19,0.08 -39.35,-34.59,0.08 -39.97,-35.40,0.08 -43.30,-39.86,0.08 -46.66,-44.31,0.08" type="driving">
            <param key="origId" value="17_1"/>
        </lane>
    </edge>
    <edge id="19" from="26.19" to="53" priority="1" type="driving" shape="25.56,19.42,0.08 23.26,17.64,0.08 21.73,16.45,0.08 20.20,15.26,0.07">
        <lane id="19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="6.43" width="5.74" shape="22.61,20.77,0.08 21.50,19.91,0.08 19.97,18.72,0.08 17.53,16.82,0.06" type="driving">
            <param key="origId" value="19_2"/>
        </lane>
    </edge>
    <edge id="2" from="2.16" to="2.begin" priority="1" type="driving" shape="-161.12,290.18 -161.53,290.87 -162.03,291.74 -162.29,292.16 -162.81,293.02 -163.07,293.45 -163.59,294.30 -163.86,294.72 -172.07,307.80">
        <lane id="2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.64" width="3.50" shape="-159.69,291.20 -160.02,291.75 -160.52,292.63 -160.80,293.07 -161.31,293.93 -161.58,294.36 -162.10,295.22 -162.38,295.66 -170.59,308.73" type="driving">
            <param key="origId" value="2_1"/>
        </lane>
    </edge>
    <edge id="22" from="53" to="5.22" priority="1" type="driving" shape="-5.74,21.80 -6.00,22.15 -6.29,22.56 -6.58,22.97 -6.86,23.38 -7.14,23.79 -7.42,24.21 -7.69,24.63 -7.96,25.05 -8.22,25.48 -8.48,25.90 -8.73,26.33 -8.98,26.77 -9.23,27.20 -9.47,27.64 -9.71,28.08">
        <lane id="22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="5.63" width="4.00" shape="-4.13,22.99 -4.38,23.32 -4.66,23.71 -4.94,24.11 -5.21,24.51 -5.48,24.91 -5.75,25.31 -6.01,25.71 -6.26,26.11 -6.51,26.52 -6.77,26.93 -7.00,27.33 -7.20,27.69" type="driving">
            <param key="origId" value="22_1"/>
        </lane>
    </edge>
    <edge id="23" from="23.end" to="23.14" priority="1" type="driving">
        <lane id="23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-294.72,-334.75,0.08 -291.08,-330.66,0.08" type="driving">
            <param key="origId" value="23_2"/>
        </lane>
        <lane id="23_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-297.33,-332.42,0.08 -293.69,-328.34,0.08" type="driving">
            <param key="origId" value="23_1"/>
        </lane>
    </edge>
    <edge id="25" from="25.13" to="25.12" priority="1" type="driving" shape="157.04,192.69,0.08 155.85,190.66,0.08 155.09,189.36,0.08 154.58,188.50,0.08 154.07,187.64,0.08 153.31,186.35,0.08 152.28,184.64,0.08 151.50,183.36,0.08 150.46,181.65,0.08 149.93,180.80,0.08 149.41,179.95,0.08 148.88,179.10,0.08 148.35,178.25,0.08 147.82,177.40,0.08 146.75,175.71,0.08 146.22,174.86,0.08 145.41,173.60,0.08 144.33,171.92,0.08 143.79,171.08,0.08 142.97,169.82,0.08 142.42,168.98,0.08 141.87,168.15,0.08 141.32,167.31,0.08 140.77,166.48,0.08 140.22,165.65,0.08 139.10,163.99,0.08 138.54,163.16,0.08 137.98,162.33,0.08 137.42,161.50,0.08 136.57,160.26,0.08 136.01,159.44,0.08 135.44,158.62,0.08 134.87,157.79,0.08 134.01,156.56,0.08 133.15,155.34,0.08 132.57,154.52,0.08 131.71,153.29,0.08 130.54,151.67,0.08 129.96,150.86,0.08 129.38,150.04,0.08 128.79,149.23,0.08 127.91,148.02,0.08 127.02,146.81,0.08 126.42,146.01,0.08 125.53,144.80,0.08 124.64,143.60,0.08 124.04,142.80,0.08 123.43,142.00,0.08 122.53,140.81,0.08 121.92,140.01,0.08 121.32,139.21,0.08 120.40,138.02,0.08 119.18,136.44,0.08 102.73,115.31,0.08 101.81,114.12,0.08 100.59,112.54,0.08 99.99,111.74,0.08 99.38,110.95,0.08 98.47,109.75,0.08 97.87,108.95,0.08 96.97,107.75,0.08 95.78,106.15,0.08 95.18,105.34,0.08 94.29,104.14,0.08 58.69,55.52,0.08">
        <lane id="25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.04" width="4.12" shape="155.19,193.60,0.08 154.07,191.70,0.08 153.32,190.40,0.08 152.81,189.55,0.08 152.30,188.69,0.08 151.54,187.40,0.08 150.52,185.71,0.08 149.74,184.43,0.08 148.71,182.73,0.08 148.18,181.88,0.08 147.66,181.03,0.08 147.13,180.19,0.08 146.60,179.34,0.08 146.08,178.50,0.08 145.01,176.81,0.08 144.48,175.96,0.08 143.68,174.71,0.08 142.60,173.03,0.08 142.06,172.20,0.08 141.25,170.94,0.08 140.70,170.11,0.08 140.15,169.28,0.08 139.60,168.44,0.08 139.05,167.62,0.08 138.51,166.80,0.08 137.39,165.14,0.08 136.83,164.31,0.08 136.27,163.48,0.08 135.72,162.66,0.08 134.87,161.42,0.08 134.32,160.61,0.08 133.75,159.79,0.08 133.18,158.96,0.08 132.33,157.74,0.08 131.47,156.53,0.08 130.89,155.70,0.08 130.03,154.48,0.08 128.87,152.87,0.08 128.28,152.05,0.08 127.71,151.24,0.08 127.13,150.44,0.08 126.25,149.23,0.08 125.37,148.04,0.08 124.77,147.24,0.08 123.87,146.02,0.08 122.99,144.83,0.08 122.40,144.04,0.08 121.79,143.24,0.08 120.89,142.05,0.08 120.28,141.25,0.08 119.68,140.46,0.08 118.77,139.28,0.08 117.55,137.70,0.08 101.11,116.57,0.08 100.18,115.38,0.08 98.96,113.79,0.08 98.35,112.99,0.08 97.74,112.20,0.08 96.83,110.99,0.08 96.22,110.18,0.08 95.32,108.98,0.08 94.13,107.38,0.08 93.53,106.57,0.08 92.63,105.36,0.08 57.92,57.95,0.08" type="driving">
            <param key="origId" value="25_1"/>
        </lane>
    </edge>
    <edge id="26" from="46" to="26.19" priority="1" type="driving" shape="45.73,39.04,0.08 45.33,38.56,0.08 45.00,38.18,0.08 44.35,37.42,0.08 43.70,36.67,0.08 43.37,36.29,0.08 42.70,35.54,0.08 42.03,34.80,0.08 41.36,34.06,0.08 40.68,33.33,0.08 40.00,32.60,0.08 39.31,31.87,0.08 38.61,31.15,0.08 37.91,30.44,0.08 37.21,29.73,0.08 36.45,28.98,0.08 36.10,28.63,0.08 35.74,28.28,0.08 35.38,27.93,0.08 35.02,27.58,0.08 34.66,27.24,0.08 34.30,26.89,0.08 33.93,26.55,0.08 33.56,26.21,0.08 33.20,25.87,0.08 32.83,25.53,0.08 32.46,25.20,0.08 32.09,24.86,0.08 31.71,24.53,0.08 31.34,24.20,0.08 30.96,23.87,0.08 30.59,23.54,0.08 30.21,23.22,0.08 29.83,22.89,0.08 29.45,22.57,0.08 29.06,22.24,0.08 28.68,21.92,0.08 28.29,21.61,0.08 27.91,21.29,0.08 27.52,20.97,0.08 27.13,20.66,0.08 26.74,20.35,0.08 26.35,20.04,0.08 25.95,19.73,0.08 25.56,19.42,0.08">
        <lane id="26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="26.24" width="4.30" shape="44.08,40.42,0.08 43.69,39.95,0.08 43.37,39.58,0.08 42.72,38.82,0.08 42.08,38.08,0.08 41.76,37.71,0.08 41.10,36.98,0.08 40.44,36.24,0.08 39.78,35.51,0.08 39.11,34.80,0.08 38.43,34.07,0.08 37.76,33.36,0.08 37.07,32.65,0.08 36.38,31.95,0.08 35.69,31.25,0.08 34.94,30.51,0.08 34.59,30.16,0.08 34.24,29.82,0.08 33.88,29.47,0.08 33.53,29.13,0.08 33.17,28.79,0.08 32.82,28.45,0.08 32.48,28.13,0.08 32.09,27.78,0.08 31.73,27.44,0.08 31.39,27.12,0.08 31.02,26.79,0.08 30.66,26.46,0.08 30.29,26.14,0.08 29.92,25.81,0.08 29.54,25.48,0.08 29.18,25.16,0.08 28.81,24.85,0.08 28.43,24.52,0.08 28.06,24.21,0.08 27.67,23.88,0.08 27.32,23.58,0.08 26.93,23.27,0.08 26.54,22.94,0.08 26.17,22.64,0.08 25.79,22.34,0.08 25.41,22.04,0.08" type="driving">
            <param key="origId" value="26_1"/>
        </lane>
    </edge>
    <edge id="3" from="8.3" to="3.1" priority="1" type="driving" shape="26.92,17.85,0.08 27.62,18.45,0.08 28.37,19.11,0.08 29.15,19.79,0.08 29.52,20.12,0.08 29.89,20.46,0.08 30.25,20.80,0.08 30.61,21.15,0.08 30.96,21.50,0.08 31.32,21.86,0.08 31.66,22.22,0.08 33.18,23.82,0.08 33.52,24.18,0.08 34.20,24.92,0.08 34.88,25.65,0.08 35.21,26.02,0.08 35.88,26.76,0.08 36.55,27.51,0.08 37.21,28.26,0.08 37.97,29.13,0.08">
        <lane id="3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.46" width="4.50" shape="29.54,17.14,0.08 29.85,17.42,0.08 30.63,18.10,0.08 31.03,18.45,0.08 31.42,18.81,0.08 31.81,19.18,0.08 32.19,19.55,0.08 32.55,19.91,0.08 32.93,20.29,0.08 33.29,20.67,0.08 34.81,22.27,0.08 35.17,22.65,0.08 35.85,23.39,0.08 36.54,24.13,0.08 36.88,24.51,0.08 37.55,25.26,0.08 38.23,26.02,0.08 38.90,26.78,0.08 39.57,27.54,0.08" type="driving">
            <param key="origId" value="3_1"/>
        </lane>
    </edge>
    <edge id="35" from="246" to="35.28" priority="1" type="driving" shape="10.66,-20.30,0.04 10.87,-20.59,0.04 11.17,-20.99,0.04 11.45,-21.40,0.04 11.74,-21.81,0.04 12.02,-22.23,0.04 12.30,-22.64,0.04 12.57,-23.06,0.04 12.84,-23.48,0.04 13.10,-23.91,0.04 13.36,-24.33,0.04 13.62,-24.76,0.04 13.87,-25.19,0.04 14.12,-25.63,0.04 14.37,-26.06,0.04">
        <lane id="35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="6.49" width="4.30" shape="8.92,-21.56,0.04 9.14,-21.87,0.04 9.42,-22.24,0.04 9.68,-22.63,0.04 9.97,-23.03,0.04 10.24,-23.43,0.04 10.51,-23.83,0.04 10.76,-24.22,0.04 11.02,-24.62,0.04 11.27,-25.03,0.04 11.53,-25.45,0.04 11.77,-25.86,0.04 12.01,-26.26,0.04 12.26,-26.70,0.04 12.43,-27.00,0.04" type="driving">
            <param key="origId" value="35_1"/>
        </lane>
    </edge>
    <edge id="5" from="5.22" to="226" priority="1" type="driving" shape="-9.71,28.08 -13.79,35.72">
        <lane id="5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="6.76" width="4.00" shape="-8.66,30.35 -11.84,36.32" type="driving">
            <param key="origId" value="5_1"/>
        </lane>
    </edge>

    <junction id="13.end" type="priority" x="163.10" y="203.10" z="0.08" incLanes="-13_0" intLanes=":13.end_0_0" shape="163.10,203.10,0.08 166.96,200.85,0.08 163.10,203.10,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="14.0" type="priority" x="-69.36" y="-72.68" z="0.08" incLanes="0_0 14_0 14_1" intLanes=":14.0_0_0 :14.0_1_0 :14.0_1_1" shape="-71.97,-70.34,0.08 -63.85,-77.00,0.08 -64.02,-77.21,0.08 -72.18,-70.60,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="193" type="priority" x="72.13" y="-141.14" z="0.04" incLanes="-7_0 -15_0" intLanes=":193_0_0 :193_1_0" shape="112.07,-212.41,0.04 103.36,-216.46,0.04 32.10,-69.22,0.04 39.23,-65.60,0.04">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2.16" type="priority" x="-161.12" y="290.18" incLanes="16_0 -2_0" intLanes=":2.16_0_0 :2.16_1_0" shape="-158.02,291.81 -164.07,288.29 -164.20,288.52 -158.19,292.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2.begin" type="priority" x="-172.07" y="307.80" incLanes="2_0" intLanes=":2.begin_0_0" shape="-172.07,307.80 -169.11,309.66 -172.07,307.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="212" type="priority" x="-25.46" y="-26.86" z="0.08" incLanes="-10_0 -10_1" intLanes=":212_0_0 :212_1_0" shape="-19.06,-17.87,0.08 -16.34,-21.02,0.08 -15.25,-23.20,0.08 -14.37,-28.56,0.08 -18.31,-29.30,0.08 -21.23,-30.13,0.08 -23.51,-31.25,0.08 -25.52,-32.83,0.08 -27.65,-35.06,0.08 -30.27,-38.12,0.08 -35.62,-33.61,0.08 -32.44,-29.93,0.08 -29.97,-27.31,0.08 -27.82,-25.26,0.08 -25.56,-23.33,0.08 -22.78,-21.02,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="226" type="priority" x="-21.37" y="49.10" incLanes="5_0 -16_0" intLanes=":226_0_0 :226_1_0" shape="-10.08,37.26 -19.10,33.34 -21.66,39.43 -23.48,43.97 -24.97,47.72 -26.60,51.40 -28.79,55.76 -32.00,61.53 -25.92,65.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="23.14" type="priority" x="-294.90" y="-327.06" z="0.08" incLanes="-14_0 23_0 23_1" intLanes=":23.14_0_0 :23.14_1_0 :23.14_1_1" shape="-297.51,-324.73,0.08 -289.67,-331.71,0.08 -289.77,-331.83,0.08 -297.61,-324.84,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="23.end" type="priority" x="-298.64" y="-331.26" z="0.08" incLanes="-23_0" intLanes=":23.end_0_0" shape="-298.64,-331.26,0.08 -301.25,-328.93,0.08 -298.64,-331.26,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="237" type="priority" x="18.64" y="-38.77" z="0.06" incLanes="-30_0 -28_0" intLanes=":237_0_0 :237_1_0" shape="27.47,-50.64,0.06 23.86,-52.36,0.06 21.56,-47.41,0.06 19.72,-43.66,0.06 17.87,-40.73,0.06 15.54,-38.28,0.06 12.25,-35.93,0.06 7.54,-33.34,0.06 9.79,-28.91,0.06 10.66,-29.25,0.06 10.89,-29.24,0.06 10.99,-29.10,0.06 10.96,-28.84,0.06 10.78,-28.47,0.06 14.56,-26.41,0.06">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="24.21" type="priority" x="21.01" y="-35.91" z="0.04" incLanes="-21_0" intLanes=":24.21_0_0" shape="24.68,-34.31,0.04 21.01,-35.91,0.04 24.68,-34.31,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="246" type="priority" x="-0.32" y="-8.97" z="0.04" incLanes="-20_0 -29_0 -11_0" intLanes=":246_0_0 :246_1_0 :246_6_0 :246_3_0 :246_4_0 :246_5_0" shape="-17.26,6.13,0.04 22.05,-5.04,0.04 20.99,-7.40,0.04 19.60,-9.08,0.04 18.21,-10.40,0.04 17.11,-11.71,0.04 16.63,-13.35,0.04 17.06,-15.66,0.04 7.18,-22.82,0.04 4.38,-19.49,0.04 1.53,-17.11,0.04 -1.37,-15.70,0.04 -4.34,-15.24,0.04 -7.36,-15.74,0.04 -10.44,-17.20,0.04 -19.41,-9.42,0.04">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="101000" foes="101000" cont="1"/>
        <request index="3" response="000000" foes="100100" cont="0"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001010" foes="001110" cont="0"/>
    </junction>
    <junction id="25.12" type="priority" x="58.69" y="55.52" z="0.08" incLanes="25_0 -12_0" intLanes=":25.12_0_0 :25.12_1_0" shape="56.26,59.16,0.08 63.18,54.09,0.08 62.64,53.12,0.08 62.39,52.35,0.08 62.19,51.92,0.08 61.83,51.38,0.08 54.56,56.66,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25.13" type="priority" x="157.04" y="192.69" z="0.08" incLanes="13_0 -25_0" intLanes=":25.13_0_0 :25.13_1_0" shape="153.56,194.89,0.08 160.98,190.57,0.08 160.82,190.30,0.08 153.41,194.64,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26.19" type="priority" x="25.56" y="19.42" z="0.08" incLanes="26_0" intLanes=":26.19_0_0" shape="24.07,23.72,0.08 26.75,20.36,0.08 24.37,18.50,0.08 20.85,23.04,0.08 21.98,23.43,0.08 22.95,23.31,0.08 23.47,23.38,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="29.24" type="priority" x="16.51" y="-25.41" z="0.04" incLanes="-24_0" intLanes=":29.24_0_0" shape="20.25,-23.98,0.04 16.57,-25.55,0.04 16.44,-25.25,0.04 20.14,-23.73,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3.1" type="priority" x="37.97" y="29.13" z="0.08" incLanes="3_0" intLanes=":3.1_0_0" shape="38.07,29.24,0.08 41.46,26.29,0.08 41.26,26.06,0.08 37.87,29.02,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="30.18" type="priority" x="7.88" y="-27.99" z="0.08" incLanes="-18_0" intLanes=":30.18_0_0" shape="9.24,-28.64,0.08 7.12,-33.12,0.08 6.07,-32.70,0.08 5.69,-32.62,0.08 5.31,-32.54,0.08 4.86,-32.41,0.08 4.27,-32.18,0.08 6.51,-27.36,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="31.20" type="priority" x="-11.06" y="4.03" incLanes="-31_0" intLanes=":31.20_0_0" shape="-17.00,6.96 -10.69,5.38 -11.30,2.66 -17.68,3.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="32.17" type="priority" x="-20.84" y="-17.51" z="0.08" incLanes="-32_0" intLanes=":32.17_0_0" shape="-23.06,-13.00,0.08 -19.75,-16.48,0.08 -21.93,-18.54,0.08 -24.81,-15.50,0.08 -24.11,-14.62,0.08 -23.76,-13.88,0.08 -23.49,-13.47,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35.28" type="priority" x="14.37" y="-26.06" z="0.04" incLanes="35_0" intLanes=":35.28_0_0" shape="14.45,-26.20,0.04 10.67,-28.26,0.04 10.57,-28.08,0.04 14.29,-25.92,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="36.18" type="priority" x="-4.42" y="-23.72" z="0.08" incLanes="-36_0" intLanes=":36.18_0_0" shape="-2.93,-23.98,0.08 -3.78,-29.23,0.08 -6.71,-28.87,0.08 -5.92,-23.50,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="37" type="priority" x="-46.26" y="-47.24" z="0.08" incLanes="17_0 -0_0 -0_1" intLanes=":37_0_0 :37_1_0 :37_1_1" shape="-48.33,-43.04,0.08 -39.41,-49.80,0.08 -42.04,-53.25,0.08 -50.34,-46.82,0.08 -49.52,-45.47,0.08 -49.33,-44.93,0.08 -49.13,-44.40,0.08 -48.84,-43.79,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="4.34" type="priority" x="15.40" y="-2.11" incLanes="-34_0" intLanes=":4.34_0_0" shape="15.66,-0.68 22.70,-2.24 22.00,-5.23 15.02,-3.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="46" type="priority" x="47.06" y="40.66" z="0.08" incLanes="12_0 -1_0" intLanes=":46_0_0 :46_1_0" shape="45.29,44.81,0.08 52.28,39.16,0.08 51.18,38.01,0.08 50.30,37.30,0.08 49.81,36.84,0.08 49.21,36.14,0.08 42.43,41.79,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5.22" type="priority" x="-9.71" y="28.08" incLanes="22_0" intLanes=":5.22_0_0" shape="-5.46,28.68 -8.98,26.76 -10.42,29.41 -6.89,31.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53" type="priority" x="5.44" y="10.34" z="0.04" incLanes="19_0 -4_0 -9_0" intLanes=":53_0_0 :53_1_0 :53_2_0 :53_3_0 :53_6_0 :53_5_0" shape="15.76,19.09,0.04 25.26,9.85,0.04 22.27,-4.39,0.04 -17.05,6.78,0.04 -16.08,8.97,0.04 -14.86,10.53,0.04 -13.64,11.76,0.04 -12.68,12.99,0.04 -12.24,14.53,0.04 -12.58,16.70,0.04 -2.53,24.19,0.04 0.51,20.64,0.04 3.55,18.18,0.04 6.60,16.79,0.04 9.65,16.48,0.04 12.71,17.24,0.04">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="101000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000011" cont="0"/>
        <request index="4" response="100010" foes="100010" cont="1"/>
        <request index="5" response="000000" foes="010010" cont="0"/>
    </junction>
    <junction id="6.11" type="priority" x="-16.31" y="-15.58" z="0.08" incLanes="-6_0" intLanes=":6.11_0_0" shape="-15.11,-14.70,0.08 -12.23,-18.32,0.08 -13.24,-18.85,0.08 -13.62,-19.00,0.08 -13.98,-19.17,0.08 -14.40,-19.42,0.08 -14.92,-19.81,0.08 -17.46,-16.51,0.08 -16.60,-15.79,0.08 -16.30,-15.55,0.08 -16.00,-15.32,0.08 -15.62,-15.05,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7.33" type="priority" x="107.68" y="-216.73" z="0.04" incLanes="-33_0" intLanes=":7.33_0_0" shape="107.74,-216.86,0.04 104.30,-218.47,0.04 104.17,-218.20,0.04 107.62,-216.60,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8.3" type="priority" x="26.92" y="17.85" z="0.08" incLanes="-8_0" intLanes=":8.3_0_0" shape="28.05,18.83,0.08 30.98,15.42,0.08 30.21,14.60,0.08 29.75,13.96,0.08 29.44,13.59,0.08 28.97,13.15,0.08 25.78,16.87,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9.27" type="priority" x="-12.06" y="27.02" incLanes="-27_0" intLanes=":9.27_0_0" shape="-12.00,26.88 -15.70,25.35 -15.81,25.61 -12.12,27.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":246_6_0" type="internal" x="10.79" y="-13.48" incLanes=":246_2_0 -11_0 -29_0" intLanes=":246_3_0 :246_5_0"/>
    <junction id=":53_6_0" type="internal" x="-6.71" y="15.14" incLanes=":53_4_0 -9_0 19_0" intLanes=":53_1_0 :53_5_0"/>

    <connection from="-0" to="-10" fromLane="0" toLane="0" shape="-43.40,-52.15,0.08 -43.08,-51.74,0.08 -42.76,-51.33,0.08 -42.44,-50.91,0.08 -42.13,-50.50,0.08 -42.06,-50.41,0.08 -40.79,-48.73,0.08" via=":37_1_0" dir="s" state="M">
        <param key="origId" value="38_-2"/>
    </connection>
    <connection from="-0" to="-10" fromLane="1" toLane="1" shape="-46.15,-49.99,0.08 -45.84,-49.60,0.08 -45.53,-49.19,0.08 -45.22,-48.79,0.08 -44.92,-48.39,0.08 -44.85,-48.30,0.08 -43.59,-46.63,0.08" via=":37_1_1" dir="s" state="M">
        <param key="origId" value="38_-1"/>
    </connection>
    <connection from="-1" to="-12" fromLane="0" toLane="0" shape="47.70,37.47,0.08 48.33,38.24,0.08 48.63,38.62,0.08 49.01,39.08,0.08 50.33,40.72,0.08" via=":46_1_0" dir="s" state="M">
        <param key="origId" value="47_-1"/>
    </connection>
    <connection from="-10" to="-36" fromLane="0" toLane="0" shape="-31.59,-36.97,0.08 -30.95,-36.21,0.08 -30.58,-35.77,0.08 -30.26,-35.39,0.08 -29.44,-34.44,0.08 -29.12,-34.08,0.08 -28.80,-33.74,0.08 -28.47,-33.40,0.08 -28.13,-33.06,0.08 -27.78,-32.74,0.08 -27.43,-32.42,0.08 -27.08,-32.10,0.08 -26.72,-31.80,0.08 -26.35,-31.50,0.08 -25.98,-31.20,0.08 -25.61,-30.92,0.08 -25.23,-30.64,0.08 -24.84,-30.36,0.08 -24.45,-30.09,0.08 -24.06,-29.83,0.08 -23.67,-29.58,0.08 -23.27,-29.33,0.08 -22.86,-29.09,0.08 -22.46,-28.85,0.08 -22.05,-28.62,0.08 -21.86,-28.51,0.08 -21.65,-28.40,0.08 -21.23,-28.17,0.08 -20.82,-27.96,0.08 -20.40,-27.75,0.08 -19.98,-27.54,0.08 -19.73,-27.42,0.08 -19.32,-27.24,0.08 -18.92,-27.06,0.08 -18.52,-26.90,0.08 -18.11,-26.75,0.08 -17.70,-26.60,0.08 -17.29,-26.46,0.08 -16.88,-26.34,0.08 -16.46,-26.22,0.08 -16.05,-26.11,0.08 -15.63,-26.01,0.08 -15.21,-25.92,0.08 -14.75,-25.84,0.08" via=":212_0_0" dir="R" state="M">
        <param key="origId" value="221_-1"/>
    </connection>
    <connection from="-10" to="-6" fromLane="1" toLane="0" shape="-34.28,-34.73,0.08 -33.64,-33.97,0.08 -32.93,-33.13,0.08 -32.61,-32.76,0.08 -32.29,-32.39,0.08 -31.97,-32.03,0.08 -31.64,-31.67,0.08 -31.31,-31.31,0.08 -30.98,-30.96,0.08 -30.64,-30.61,0.08 -30.30,-30.27,0.08 -29.95,-29.93,0.08 -29.61,-29.59,0.08 -29.23,-29.22,0.08 -28.87,-28.89,0.08 -28.52,-28.55,0.08 -28.16,-28.22,0.08 -27.80,-27.89,0.08 -27.44,-27.57,0.08 -27.08,-27.24,0.08 -26.71,-26.92,0.08 -26.35,-26.60,0.08 -25.98,-26.28,0.08 -25.71,-26.06,0.08 -24.12,-24.69,0.08 -21.17,-22.23,0.08 -20.63,-21.79,0.08 -19.85,-21.16,0.08 -17.71,-19.45,0.08" via=":212_1_0" dir="s" state="M">
        <param key="origId" value="213_-1"/>
    </connection>
    <connection from="-11" to="35" fromLane="0" toLane="0" shape="-13.04,-16.18,0.08 -12.61,-15.98,0.08 -12.20,-15.82,0.08 -11.79,-15.67,0.08 -11.37,-15.53,0.08 -10.95,-15.41,0.07 -10.52,-15.30,0.07 -10.10,-15.19,0.07 -9.68,-15.10,0.06 -9.25,-15.01,0.06 -8.84,-14.94,0.05 -8.41,-14.87,0.04 -8.02,-14.81,0.04 -7.63,-14.77,0.03 -7.24,-14.73,0.03 -6.85,-14.70,0.02 -6.46,-14.68,0.02 -6.07,-14.67,0.01 -5.68,-14.66,0.01 -5.29,-14.67,0.01 -4.90,-14.70,0.01 -4.52,-14.73 -4.13,-14.77 -3.75,-14.83 -3.33,-14.91 -3.18,-14.94 -1.58,-15.30 -0.54,-15.53 -0.13,-15.63 0.26,-15.73 0.64,-15.84 1.03,-15.95 1.41,-16.08 1.79,-16.23 2.16,-16.38 2.54,-16.54 2.90,-16.71 3.27,-16.89 3.62,-17.09 3.98,-17.29,0.01 4.33,-17.51,0.01 4.67,-17.74,0.01 5.01,-17.97,0.01 5.33,-18.22,0.01 5.66,-18.48,0.01 5.97,-18.75,0.02 6.28,-19.04,0.02 6.57,-19.32,0.02 6.89,-19.65,0.02 7.22,-20.00,0.03 7.55,-20.35,0.03 7.87,-20.70,0.03 8.19,-21.06,0.03 8.36,-21.26,0.03 8.76,-21.73,0.04" via=":246_4_0" dir="r" state="m">
        <param key="origId" value="313_-1"/>
    </connection>
    <connection from="-11" to="-34" fromLane="0" toLane="0" shape="-13.04,-16.18,0.08 -12.61,-15.98,0.08 -12.20,-15.82,0.08 -11.79,-15.67,0.08 -11.37,-15.53,0.08 -10.95,-15.41,0.07 -10.52,-15.30,0.07 -10.10,-15.19,0.07 -9.68,-15.10,0.06 -9.25,-15.01,0.06 -8.84,-14.94,0.05 -8.41,-14.87,0.04 -8.02,-14.81,0.04 -7.63,-14.77,0.03 -7.24,-14.73,0.03 -6.85,-14.70,0.02 -6.46,-14.68,0.02 -6.07,-14.67,0.01 -5.68,-14.66,0.01 -5.29,-14.67,0.01 -4.90,-14.70,0.01 -4.52,-14.73 -4.13,-14.77 -3.75,-14.83 -3.33,-14.91 -3.18,-14.94 -0.87,-12.25 0.02,-10.29 0.43,-10.36 0.85,-10.42 1.27,-10.46 1.69,-10.49 2.11,-10.50 2.53,-10.49 2.97,-10.47 3.08,-10.46 3.36,-10.43 3.79,-10.38 4.21,-10.31 4.62,-10.23 5.03,-10.13 5.43,-10.02 5.84,-9.89 6.23,-9.75 6.64,-9.59 6.78,-9.52 7.00,-9.43 7.40,-9.23 7.57,-9.14 7.75,-9.05 8.14,-8.81 8.21,-8.77 8.59,-8.52 8.93,-8.28 9.27,-8.03 9.60,-7.76 9.91,-7.48 10.22,-7.19 10.51,-6.89 10.79,-6.57 11.06,-6.25 11.32,-5.92 11.57,-5.58 11.80,-5.23 12.02,-4.87 12.23,-4.50 12.43,-4.13 12.61,-3.75 12.77,-3.36 12.92,-2.96 13.07,-2.54 13.11,-2.42" via=":246_5_0" dir="s" state="m">
        <param key="origId" value="290_-1"/>
    </connection>
    <connection from="-12" to="-25" fromLane="0" toLane="0" via=":25.12_1_0" dir="s" state="M"/>
    <connection from="-13" to="13" fromLane="0" toLane="0" via=":13.end_0_0" dir="t" state="M"/>
    <connection from="-14" to="-23" fromLane="0" toLane="0" via=":23.14_0_0" dir="s" state="M"/>
    <connection from="-15" to="-33" fromLane="0" toLane="0" shape="33.95,-68.26,0.04 34.89,-70.14,0.04 35.83,-72.02,0.04 52.17,-104.87,0.04 52.83,-106.20,0.04 53.49,-107.55,0.04 53.92,-108.44,0.04 54.36,-109.34,0.04 87.51,-178.09,0.04 88.15,-179.44,0.04 89.01,-181.24,0.04 89.65,-182.59,0.04 105.09,-215.67,0.04" via=":193_1_0" dir="s" state="M">
        <param key="origId" value="199_-1"/>
    </connection>
    <connection from="-16" to="-27" fromLane="0" toLane="0" shape="-30.70,62.29 -30.46,61.86 -29.98,61.00 -29.69,60.48 -28.68,58.64 -26.59,54.83 -26.35,54.40 -26.13,53.97 -25.90,53.54 -25.68,53.11 -25.46,52.68 -25.24,52.24 -25.02,51.81 -24.81,51.37 -24.61,50.93 -24.40,50.49 -24.20,50.05 -24.00,49.61 -23.81,49.16 -23.61,48.72 -23.42,48.27 -23.24,47.82 -23.06,47.37 -22.88,46.92 -22.47,45.89 -22.28,45.41 -22.09,44.94 -21.90,44.47 -21.71,44.00 -21.51,43.53 -21.32,43.06 -21.12,42.59 -20.91,42.13 -20.71,41.66 -20.51,41.19 -20.30,40.73 -20.09,40.27 -19.88,39.80 -19.66,39.34 -19.45,38.88 -18.86,37.63 -18.44,36.73 -18.03,35.83 -17.62,34.93 -17.26,34.11" via=":226_1_0" dir="s" state="M">
        <param key="origId" value="234_-1"/>
    </connection>
    <connection from="-18" to="-30" fromLane="0" toLane="0" via=":30.18_0_0" dir="s" state="M"/>
    <connection from="-2" to="-16" fromLane="0" toLane="0" via=":2.16_1_0" dir="s" state="M"/>
    <connection from="-20" to="-32" fromLane="0" toLane="0" shape="-14.57,2.64 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.27 -14.63,0.10 -14.60,-0.34 -14.58,-0.77 -14.57,-1.17 -14.57,-1.58 -14.57,-1.98 -14.59,-2.38 -14.61,-2.79 -14.65,-3.19 -14.69,-3.60 -14.75,-4.00 -14.81,-4.41 -14.89,-4.81 -14.98,-5.21 -15.07,-5.61,0.01 -15.18,-6.01,0.01 -15.31,-6.43,0.01 -15.36,-6.59,0.01 -15.51,-7.01,0.02 -15.66,-7.41,0.02 -15.82,-7.81,0.03 -16.00,-8.21,0.03 -16.18,-8.60,0.04 -16.37,-8.99,0.04 -16.58,-9.38,0.05 -16.79,-9.76,0.05 -17.02,-10.13,0.06 -17.26,-10.50,0.06 -17.52,-10.88,0.06 -17.62,-11.03,0.06" via=":246_0_0" dir="s" state="M">
        <param key="origId" value="297_-2"/>
    </connection>
    <connection from="-20" to="35" fromLane="0" toLane="0" shape="-14.57,2.64 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.26 -14.62,0.06 -14.59,-0.40 -14.53,-1.01 -14.44,-1.62 -14.33,-2.23 -14.20,-2.83 -14.04,-3.43 -13.86,-4.03 -13.67,-4.61 -13.44,-5.19 -13.20,-5.76 -12.94,-6.32 -12.66,-6.86 -12.36,-7.40 -12.03,-7.93 -11.70,-8.43 -11.45,-8.78 -11.31,-8.97 -10.96,-9.43 -10.56,-9.90 -10.15,-10.36 -9.74,-10.78 -9.58,-10.94 -9.27,-11.24 -8.82,-11.64 -8.34,-12.03 -7.86,-12.41 -7.36,-12.76 -6.84,-13.10 -6.32,-13.42 -5.78,-13.72 -5.23,-14.00 -4.68,-14.26 -4.11,-14.50 -3.54,-14.72 -2.96,-14.92 -2.37,-15.10 -1.81,-15.25 -2.29,-18.35 -1.37,-19.03 -1.05,-19.09 -0.77,-19.15 -0.49,-19.21 -0.21,-19.28 0.08,-19.35 0.36,-19.43 0.64,-19.51 0.92,-19.60 1.20,-19.70 1.49,-19.80 1.77,-19.92 2.05,-20.04,0.01 2.33,-20.17,0.01 2.61,-20.30,0.01 2.88,-20.45,0.01 3.15,-20.60,0.01 3.42,-20.77,0.01 3.69,-20.94,0.02 3.96,-21.13,0.02 4.22,-21.33,0.02 4.54,-21.61,0.02 4.87,-21.92,0.03 5.20,-22.22,0.03 5.53,-22.53,0.03 5.86,-22.86,0.03 6.03,-23.02,0.03 6.45,-23.46,0.04" via=":246_1_0" dir="L" state="M">
        <param key="origId" value="299_-4"/>
    </connection>
    <connection from="-20" to="-34" fromLane="0" toLane="0" shape="-14.57,2.64 -14.62,2.08 -14.65,1.46 -14.65,0.84 -14.63,0.26 -14.62,0.05 -14.58,-0.51 -14.51,-1.13 -14.42,-1.74 -14.30,-2.35 -14.17,-2.95 -14.01,-3.55 -13.83,-4.14 -13.62,-4.73 -13.40,-5.30 -13.15,-5.87 -12.89,-6.43 -12.60,-6.97 -12.30,-7.50 -12.04,-7.93 -11.71,-8.42 -11.43,-8.81 -11.07,-9.29 -10.68,-9.77 -10.27,-10.23 -9.86,-10.66 -9.58,-10.94 -9.15,-11.34 -8.69,-11.75 -8.21,-12.14 -7.72,-12.51 -7.21,-12.86 -6.70,-13.19 -6.17,-13.51 -5.63,-13.80 -5.08,-14.08 -4.52,-14.33 -3.95,-14.57 -3.38,-14.78 -2.80,-14.97 -2.20,-15.14 -1.58,-15.30 -0.97,-15.43 -0.37,-15.53 0.24,-15.62 0.85,-15.68 1.47,-15.72 2.08,-15.73 2.69,-15.73 3.28,-15.70 3.53,-15.68 3.93,-15.65 4.53,-15.57 5.14,-15.48 5.74,-15.37 6.34,-15.23 6.94,-15.07 7.53,-14.89 8.11,-14.70 8.67,-14.49 8.94,-14.37 9.27,-14.23 9.80,-13.99 10.09,-13.84 10.39,-13.70 10.88,-13.43 11.12,-13.29 11.62,-12.99 12.14,-12.65 12.64,-12.29 13.14,-11.91 13.62,-11.51 14.09,-11.10 14.54,-10.67 14.98,-10.22 15.39,-9.76 15.80,-9.27 16.18,-8.78 16.55,-8.27 16.89,-7.74 17.22,-7.20 17.52,-6.65 17.80,-6.08 18.06,-5.51 18.30,-4.92 18.50,-4.37 18.57,-4.15" via=":246_2_0" dir="t" state="m">
        <param key="origId" value="267_-4"/>
    </connection>
    <connection from="-21" to="-24" fromLane="0" toLane="0" via=":24.21_0_0" dir="s" state="M"/>
    <connection from="-23" to="23" fromLane="0" toLane="1" via=":23.end_0_0" dir="t" state="M"/>
    <connection from="-24" to="-29" fromLane="0" toLane="0" via=":29.24_0_0" dir="s" state="M"/>
    <connection from="-25" to="-13" fromLane="0" toLane="0" via=":25.13_1_0" dir="s" state="M"/>
    <connection from="-27" to="-9" fromLane="0" toLane="0" via=":9.27_0_0" dir="s" state="M"/>
    <connection from="-28" to="-15" fromLane="0" toLane="0" shape="12.97,-27.98,0.04 16.93,-35.10,0.04 17.67,-36.42,0.04 18.59,-38.04,0.04 19.09,-38.91,0.04 19.52,-39.65,0.04 20.02,-40.52,0.04 20.90,-42.03,0.04 21.14,-42.45,0.04 21.38,-42.87,0.04 21.61,-43.29,0.04 21.84,-43.71,0.04 22.06,-44.14,0.04 22.29,-44.57,0.04 22.50,-45.00,0.04 22.71,-45.42,0.04 24.75,-49.61,0.04 25.65,-51.46,0.04" via=":237_1_0" dir="s" state="m">
        <param key="origId" value="242_-1"/>
    </connection>
    <connection from="-29" to="-34" fromLane="0" toLane="0" shape="16.07,-17.55,0.03 15.96,-17.06,0.03 15.85,-16.58,0.03 15.74,-16.11,0.03 15.65,-15.65,0.03 15.57,-15.20,0.02 15.52,-14.80,0.02 15.48,-14.40,0.02 15.46,-14.01,0.02 15.46,-13.61,0.02 15.47,-13.22,0.01 15.49,-12.83,0.01 15.53,-12.44,0.01 15.59,-12.06,0.01 15.65,-11.68,0.01 15.73,-11.30,0.01 15.82,-10.93 15.92,-10.57 16.04,-10.21 16.16,-9.85 16.30,-9.50 16.44,-9.16 16.61,-8.79 16.67,-8.68 18.09,-5.42 18.31,-4.83 18.50,-4.30" via=":246_3_0" dir="s" state="M">
        <param key="origId" value="248_-1"/>
    </connection>
    <connection from="-30" to="-15" fromLane="0" toLane="0" shape="8.68,-31.12,0.08 9.11,-31.35,0.08 9.52,-31.56,0.08 9.92,-31.79,0.08 10.32,-32.01,0.08 10.71,-32.25,0.08 11.11,-32.49,0.08 11.49,-32.74,0.08 11.88,-32.99,0.08 12.26,-33.25,0.08 12.64,-33.51,0.08 13.01,-33.78,0.08 13.38,-34.06,0.08 13.75,-34.34,0.08 14.11,-34.63,0.07 14.46,-34.92,0.07 14.82,-35.22,0.07 15.16,-35.53,0.07 15.51,-35.84,0.07 15.85,-36.15,0.07 16.18,-36.48,0.07 16.35,-36.64,0.07 16.69,-36.98,0.06 17.02,-37.32,0.06 17.34,-37.66,0.06 17.66,-38.01,0.06 17.97,-38.36,0.06 18.28,-38.71,0.05 18.58,-39.07,0.05 18.88,-39.43,0.05 19.17,-39.80,0.05 19.46,-40.17,0.04 19.74,-40.55,0.04 20.02,-40.93,0.04 20.29,-41.31,0.04 20.55,-41.70,0.04 20.81,-42.09,0.04 21.07,-42.49,0.04 21.32,-42.89,0.04 21.56,-43.29,0.04 21.80,-43.70,0.04 22.03,-44.11,0.04 22.25,-44.52,0.04 22.48,-44.94,0.04 22.60,-45.19,0.04 24.39,-49.78,0.04 25.31,-51.62,0.04" via=":237_0_0" dir="s" state="M">
        <param key="origId" value="238_-1"/>
    </connection>
    <connection from="-31" to="-20" fromLane="0" toLane="0" via=":31.20_0_0" dir="s" state="M"/>
    <connection from="-32" to="17" fromLane="0" toLane="0" via=":32.17_0_0" dir="s" state="M"/>
    <connection from="-33" to="-7" fromLane="0" toLane="0" via=":7.33_0_0" dir="s" state="M"/>
    <connection from="-34" to="-4" fromLane="0" toLane="0" via=":4.34_0_0" dir="s" state="M"/>
    <connection from="-36" to="-18" fromLane="0" toLane="0" via=":36.18_0_0" dir="s" state="M"/>
    <connection from="-4" to="-8" fromLane="0" toLane="0" shape="19.16,-1.60 19.23,-1.04 19.29,-0.45 19.31,-0.18 19.34,0.24 19.36,0.68 19.40,1.08 19.44,1.48 19.48,1.88 19.54,2.29 19.60,2.69 19.67,3.09 19.74,3.49 19.83,3.89 19.92,4.29 20.03,4.69 20.14,5.09 20.26,5.48,0.01 20.39,5.88,0.01 20.53,6.27,0.01 20.69,6.68,0.02 20.77,6.89,0.02 20.95,7.30,0.02 21.13,7.70,0.03 21.33,8.10,0.03 21.53,8.49,0.04 21.74,8.88,0.04 21.95,9.27,0.05 22.18,9.65,0.05 22.42,10.03,0.06 22.66,10.41,0.06 22.92,10.78,0.06 23.18,11.14,0.07 23.47,11.52,0.07" via=":53_2_0" dir="s" state="M">
        <param key="origId" value="94_-2"/>
    </connection>
    <connection from="-4" to="22" fromLane="0" toLane="0" shape="19.16,-1.60 19.23,-1.04 19.29,-0.44 19.31,-0.16 19.33,0.23 19.34,0.85 19.33,1.48 19.30,2.11 19.24,2.74 19.15,3.37 19.05,3.99 18.92,4.61 18.77,5.22 18.59,5.82 18.40,6.42 18.18,7.01 17.94,7.59 17.68,8.17 17.39,8.73 17.10,9.26 16.94,9.53 16.78,9.79 16.63,10.03 16.30,10.52 15.94,11.03 15.55,11.52 15.15,12.00 14.73,12.47 14.29,12.92 13.84,13.35 13.37,13.76 12.88,14.16 12.39,14.54 11.88,14.90 11.36,15.25 10.82,15.57 10.27,15.87 9.72,16.16 9.15,16.42 8.58,16.66 7.99,16.88 7.43,17.08 7.18,17.15 6.80,17.27 6.24,17.41 6.72,20.52 5.98,21.11 5.66,21.17 5.39,21.22 5.12,21.27 4.84,21.33 4.56,21.40 4.29,21.46 4.01,21.53 3.73,21.61 3.44,21.70 3.16,21.79 2.88,21.89 2.59,21.99 2.31,22.11 2.03,22.23 1.74,22.36 1.46,22.50 1.18,22.65 0.91,22.82 0.63,22.99 0.35,23.19 -0.11,23.57 -0.45,23.86 -0.79,24.16 -1.12,24.46 -1.59,24.91" via=":53_3_0" dir="l" state="M">
        <param key="origId" value="64_-4"/>
    </connection>
    <connection from="-4" to="-31" fromLane="0" toLane="0" shape="19.16,-1.60 19.23,-1.04 19.29,-0.44 19.31,-0.16 19.33,0.23 19.34,0.85 19.33,1.48 19.30,2.11 19.24,2.74 19.15,3.37 19.05,3.99 18.92,4.61 18.77,5.22 18.59,5.82 18.40,6.42 18.18,7.01 17.94,7.59 17.68,8.17 17.39,8.73 17.10,9.26 16.94,9.53 16.78,9.79 16.63,10.03 16.30,10.52 15.94,11.03 15.55,11.52 15.15,12.00 14.73,12.47 14.29,12.92 13.84,13.35 13.37,13.76 12.88,14.16 12.39,14.54 11.88,14.90 11.36,15.25 10.82,15.57 10.27,15.87 9.72,16.16 9.15,16.42 8.58,16.66 7.99,16.88 7.43,17.08 7.18,17.15 6.80,17.27 6.24,17.41 5.96,17.48 5.37,17.50 4.76,17.60 4.15,17.68 3.53,17.74 2.92,17.77 2.30,17.78 1.68,17.76 1.06,17.72 0.45,17.66 -0.16,17.58 -0.77,17.47 -1.38,17.34 -1.97,17.19 -2.57,17.02 -3.15,16.83 -3.73,16.62 -4.29,16.39 -4.68,16.22 -4.89,16.12 -5.39,15.88 -5.59,15.77 -5.97,15.58 -6.46,15.29 -6.71,15.14 -7.19,14.83 -7.70,14.48 -8.19,14.11 -8.67,13.72 -9.14,13.32 -9.59,12.90 -10.03,12.46 -10.45,12.01 -10.85,11.54 -11.23,11.06 -11.60,10.56 -11.95,10.05 -12.28,9.53 -12.59,9.00 -12.88,8.45 -13.15,7.89 -13.40,7.33 -13.63,6.75 -13.82,6.20 -13.90,5.98" via=":53_4_0" dir="t" state="m">
        <param key="origId" value="106_-4"/>
    </connection>
    <connection from="-6" to="-11" fromLane="0" toLane="0" via=":6.11_0_0" dir="s" state="M"/>
    <connection from="-7" to="-21" fromLane="0" toLane="0" shape="110.34,-213.14,0.04 39.32,-70.28,0.04 38.38,-68.40,0.04 37.45,-66.52,0.04" via=":193_0_0" dir="s" state="M">
        <param key="origId" value="202_-1"/>
    </connection>
    <connection from="-8" to="3" fromLane="0" toLane="0" via=":8.3_0_0" dir="s" state="M"/>
    <connection from="-9" to="-31" fromLane="0" toLane="0" shape="-11.66,19.29 -11.54,18.81 -11.43,18.33 -11.33,17.85 -11.22,17.34 -11.14,16.92 -11.09,16.51 -11.05,16.11 -11.02,15.70 -11.01,15.30 -11.02,14.90 -11.04,14.50 -11.07,14.10 -11.12,13.71 -11.18,13.32 -11.25,12.93 -11.34,12.55 -11.43,12.17 -11.54,11.79 -11.66,11.42 -11.80,11.06 -11.94,10.70 -12.10,10.32 -12.16,10.19 -13.43,7.23 -13.64,6.66 -13.83,6.12 -13.88,5.96" via=":53_5_0" dir="s" state="M">
        <param key="origId" value="191_-1"/>
    </connection>
    <connection from="0" to="-14" fromLane="0" toLane="0" via=":14.0_0_0" dir="s" state="M"/>
    <connection from="12" to="26" fromLane="0" toLane="0" shape="46.84,43.55,0.08 45.52,41.92,0.08 45.46,41.85,0.08 44.83,41.08,0.08 44.19,40.32,0.08" via=":46_0_0" dir="s" state="M">
        <param key="origId" value="51_1"/>
    </connection>
    <connection from="13" to="25" fromLane="0" toLane="0" via=":25.13_0_0" dir="s" state="M"/>
    <connection from="14" to="-0" fromLane="0" toLane="0" via=":14.0_1_0" dir="s" state="M"/>
    <connection from="14" to="-0" fromLane="1" toLane="1" via=":14.0_1_1" dir="s" state="M"/>
    <connection from="16" to="2" fromLane="0" toLane="0" via=":2.16_0_0" dir="s" state="M"/>
    <connection from="17" to="0" fromLane="0" toLane="0" shape="-46.66,-44.31,0.08 -47.93,-45.99,0.08 -47.98,-46.06,0.08 -48.28,-46.45,0.08 -48.58,-46.84,0.08 -48.88,-47.23,0.08 -49.18,-47.62,0.08" via=":37_0_0" dir="s" state="M">
        <param key="origId" value="43_1"/>
    </connection>
    <connection from="19" to="22" fromLane="0" toLane="0" shape="16.71,19.74,0.07 16.69,19.76,0.07 16.31,19.65,0.07 16.01,19.60,0.06 15.72,19.55,0.06 15.43,19.51,0.05 15.16,19.47,0.05 14.89,19.43,0.04 14.62,19.39,0.04 14.37,19.35,0.03 14.11,19.32,0.03 13.86,19.28,0.02 13.61,19.25,0.02 13.36,19.22,0.01 13.11,19.20,0.01 12.93,19.18 12.71,19.17 12.49,19.16 12.28,19.16 12.07,19.16 11.86,19.17 11.65,19.19 11.44,19.21 11.23,19.25 11.02,19.29 10.81,19.34 10.61,19.40 10.34,19.50 9.69,19.56 9.44,19.66 8.83,19.88 8.13,20.11 7.43,20.31 5.96,17.17 5.17,17.86 4.78,17.95 4.41,18.05 4.03,18.15 3.67,18.27 3.30,18.39 2.93,18.53 2.57,18.67 2.22,18.83 1.86,18.99 1.51,19.17 1.17,19.35 0.82,19.55 0.49,19.76 0.16,19.97 -0.17,20.20 -0.49,20.44 -0.80,20.69 -1.11,20.95 -1.40,21.22 -1.71,21.53 -1.89,21.71 -2.22,22.06 -2.55,22.40 -2.86,22.75 -3.18,23.11 -3.50,23.47" via=":53_0_0" dir="r" state="m">
        <param key="origId" value="89_2"/>
    </connection>
    <connection from="19" to="-31" fromLane="0" toLane="0" shape="18.43,17.53,0.07 18.38,17.50,0.07 17.99,17.30,0.07 17.64,17.13,0.06 17.28,16.98,0.06 16.92,16.83,0.05 16.57,16.69,0.05 16.21,16.56,0.04 15.85,16.44,0.04 15.49,16.33,0.03 15.13,16.23,0.03 14.76,16.14,0.02 14.40,16.06,0.02 14.03,15.99,0.01 13.66,15.94,0.01 13.34,15.90 12.98,15.86 12.63,15.84 12.28,15.84 11.92,15.84 11.57,15.87 11.21,15.90 10.86,15.95 10.51,16.02 10.17,16.10 9.83,16.19 9.49,16.30 9.12,16.44 8.52,16.68 8.34,16.75 7.80,16.95 7.21,17.15 6.62,17.32 6.03,17.46 5.54,17.47 4.94,17.58 4.33,17.66 3.72,17.73 3.10,17.76 2.48,17.78 1.86,17.77 1.24,17.74 0.63,17.68 0.02,17.61 -0.59,17.51 -1.20,17.38 -1.80,17.24 -2.39,17.08 -2.98,16.89 -3.56,16.69 -4.13,16.46 -4.70,16.21 -5.24,15.96 -5.56,15.79 -5.82,15.66 -6.34,15.37 -6.86,15.04 -7.37,14.71 -7.88,14.35 -8.36,13.97 -8.84,13.58 -9.30,13.17 -9.75,12.75 -10.18,12.30 -10.59,11.85 -10.99,11.37 -11.37,10.89 -11.73,10.39 -12.07,9.87 -12.39,9.34 -12.70,8.80 -12.98,8.25 -13.24,7.70 -13.42,7.27 -13.50,7.09 -13.70,6.54 -13.88,6.01" via=":53_1_0" dir="s" state="m">
        <param key="origId" value="177_2"/>
    </connection>
    <connection from="2" to="-2" fromLane="0" toLane="0" via=":2.begin_0_0" dir="t" state="M"/>
    <connection from="22" to="5" fromLane="0" toLane="0" via=":5.22_0_0" dir="s" state="M"/>
    <connection from="23" to="14" fromLane="0" toLane="0" via=":23.14_1_0" dir="s" state="M"/>
    <connection from="23" to="14" fromLane="1" toLane="1" via=":23.14_1_1" dir="s" state="M"/>
    <connection from="25" to="12" fromLane="0" toLane="0" via=":25.12_0_0" dir="s" state="M"/>
    <connection from="26" to="19" fromLane="0" toLane="0" via=":26.19_0_0" dir="s" state="M"/>
    <connection from="3" to="-1" fromLane="0" toLane="0" via=":3.1_0_0" dir="s" state="M"/>
    <connection from="35" to="-28" fromLane="0" toLane="0" via=":35.28_0_0" dir="s" state="M"/>
    <connection from="5" to="16" fromLane="0" toLane="0" shape="-12.02,36.66 -14.90,42.05 -15.85,43.82 -16.57,45.14 -17.53,46.90 -18.26,48.22 -19.24,49.98 -25.17,60.58 -25.47,61.10 -25.95,61.97 -26.19,62.41 -26.48,62.94 -26.97,63.82 -27.22,64.26" via=":226_0_0" dir="s" state="M">
        <param key="origId" value="227_1"/>
    </connection>

    <connection from=":13.end_0" to="13" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":14.0_0" to="-14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14.0_1" to="-0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14.0_1" to="-0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":193_0" to="-21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":193_1" to="-33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2.16_0" to="2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2.16_1" to="-16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2.begin_0" to="-2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":212_0" to="-36" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":212_1" to="-6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_0" to="16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_1" to="-27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23.14_0" to="-23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23.14_1" to="14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23.14_1" to="14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":23.end_0" to="23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":237_0" to="-15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_1" to="-15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24.21_0" to="-24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_0" to="-32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_1" to="35" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":246_2" to="-34" fromLane="0" toLane="0" via=":246_6_0" dir="t" state="m"/>
    <connection from=":246_6" to="-34" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":246_3" to="-34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":246_4" to="35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":246_5" to="-34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25.12_0" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25.12_1" to="-25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25.13_0" to="25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25.13_1" to="-13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26.19_0" to="19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29.24_0" to="-29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3.1_0" to="-1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30.18_0" to="-30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31.20_0" to="-20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32.17_0" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35.28_0" to="-28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36.18_0" to="-18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_0" to="0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_1" to="-10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_1" to="-10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4.34_0" to="-4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_0" to="26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_1" to="-12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5.22_0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_0" to="22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":53_1" to="-31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_2" to="-8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_3" to="22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":53_4" to="-31" fromLane="0" toLane="0" via=":53_6_0" dir="t" state="m"/>
    <connection from=":53_6" to="-31" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":53_5" to="-31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6.11_0" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7.33_0" to="-7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.3_0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9.27_0" to="-9" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
