<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T13:49:01.993961+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <opendrive-files value="/work/shared/reference/ogrit_maps/heckstrasse.xodr"/>
    </input>

    <output>
        <output-file value="heckstrasse.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-6.06,-75.37,105.03,10.72" origBoundary="-6.06,-72.96,105.03,10.72" projParameter="!"/>

    <type id="driving" priority="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.65"/>

    <edge id=":0.end_0" function="internal">
        <lane id=":0.end_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.67" length="4.67" width="3.10" shape="74.43,-13.70 75.30,-12.55 75.40,-11.66 74.76,-11.04 73.36,-10.69"/>
    </edge>
    <edge id=":1.end_0" function="internal">
        <lane id=":1.end_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.91" length="5.11" width="3.00" shape="-4.86,12.32 -6.44,12.41 -7.31,11.97 -7.49,11.00 -6.96,9.52"/>
    </edge>
    <edge id=":2.end_0" function="internal">
        <lane id=":2.end_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.00" length="10.23" width="4.00" shape="102.03,-76.97 105.19,-77.14 106.94,-76.26 107.28,-74.34 106.23,-71.36"/>
    </edge>
    <edge id=":9#1_0" function="internal">
        <lane id=":9#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.78" width="3.10" shape="48.86,-19.11 51.52,-18.29"/>
    </edge>
    <edge id=":cluster_0_9.0_0" function="internal">
        <lane id=":cluster_0_9.0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.71" width="3.10" shape="59.23,-15.72 49.05,-19.04"/>
    </edge>
    <edge id=":cluster_0_9.0_1" function="internal">
        <lane id=":cluster_0_9.0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.74" width="4.00" shape="59.23,-15.72 43.90,-20.53 43.36,-20.65 42.96,-20.71 42.54,-20.76 42.12,-20.78 41.70,-20.79 41.29,-20.77 40.87,-20.73 40.46,-20.67 40.05,-20.59 39.65,-20.49 39.26,-20.37 38.87,-20.22 38.49,-20.06 38.12,-19.89 37.76,-19.69 37.41,-19.47 37.07,-19.24 36.72,-18.98 36.38,-18.70 36.03,-18.41 35.68,-18.10 35.16,-17.64">
            <param key="origId" value="3_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_2" function="internal">
        <lane id=":cluster_0_9.0_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.65" length="53.68" width="4.00" shape="59.23,-15.72 43.79,-20.58 43.13,-20.88 42.51,-21.29 41.96,-21.77 41.49,-22.32 41.08,-22.94 40.77,-23.61 40.55,-24.32 40.42,-25.06 40.40,-25.81 40.48,-26.57 40.67,-27.31 40.96,-28.03 41.36,-28.73 41.69,-29.24 42.26,-30.08 42.55,-30.50 42.85,-30.93 43.15,-31.36 43.47,-31.77 43.83,-32.16 44.19,-32.56 44.56,-32.94 44.94,-33.32 45.33,-33.70 45.72,-34.07 46.11,-34.43 46.51,-34.79 46.92,-35.14 47.33,-35.48 47.75,-35.81 48.17,-36.14 62.00,-47.03">
            <param key="origId" value="6_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_3" function="internal">
        <lane id=":cluster_0_9.0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.31" length="27.98" width="3.30" shape="66.20,-41.40 64.18,-39.92 63.79,-39.63 63.40,-39.34 63.01,-39.05 62.64,-38.76 62.27,-38.46 61.90,-38.17 61.55,-37.87 61.21,-37.57 60.88,-37.26 60.56,-36.95 60.25,-36.63 59.96,-36.30 59.67,-35.96 59.39,-35.62 59.13,-35.27 58.88,-34.91 58.64,-34.54 58.41,-34.16 58.19,-33.78 57.98,-33.39 57.79,-32.99 57.60,-32.59 57.44,-32.18 57.28,-31.77 57.14,-31.35 57.01,-30.93 56.89,-30.50 56.78,-30.07 56.69,-29.63 56.62,-29.20 56.55,-28.76 56.51,-28.32 56.47,-27.88 56.45,-27.43 56.44,-26.99 56.45,-26.55 56.47,-26.10 56.50,-25.66 56.55,-25.22 56.61,-24.78 56.69,-24.34 56.77,-23.90 56.88,-23.46 57.02,-22.91 57.15,-22.46 57.27,-22.03 57.41,-21.63 57.56,-21.26 57.74,-20.88 57.98,-20.48 58.19,-20.19 58.43,-19.92 58.69,-19.67 58.97,-19.45 59.27,-19.24 59.58,-19.06 59.92,-18.90 60.33,-18.74">
            <param key="origId" value="4_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_4" function="internal">
        <lane id=":cluster_0_9.0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.14" width="4.00" shape="66.20,-41.40 63.00,-39.00 61.40,-37.80 59.41,-36.30 57.42,-34.79 55.43,-33.28 53.85,-32.07 52.26,-30.86 50.68,-29.64 48.70,-28.11 47.52,-27.20 46.34,-26.28 44.77,-25.05 43.59,-24.12 42.02,-22.89 40.45,-21.65 38.89,-20.41 37.33,-19.17 35.22,-17.49">
            <param key="origId" value="8_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_5" function="internal">
        <lane id=":cluster_0_9.0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.12" width="4.00" shape="31.05,-23.15 33.05,-24.65 35.45,-26.45 37.04,-27.65 38.63,-28.86 40.22,-30.06 41.81,-31.27 43.79,-32.79 45.77,-34.31 47.35,-35.53 48.54,-36.45 50.12,-37.67 52.48,-39.51 54.05,-40.74 56.02,-42.28 57.59,-43.52 59.54,-45.06 62.03,-47.04">
            <param key="origId" value="7_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_6" function="internal">
        <lane id=":cluster_0_9.0_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.57" width="3.30" shape="33.11,-20.40 33.65,-20.81 34.09,-21.13 34.55,-21.43 35.03,-21.73 35.51,-22.00 36.01,-22.25 36.51,-22.49 37.03,-22.70">
            <param key="origId" value="5_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_9" function="internal">
        <lane id=":cluster_0_9.0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.19" width="3.30" shape="37.03,-22.70 37.55,-22.90 38.07,-23.08 38.61,-23.24 39.15,-23.37 39.69,-23.49 40.24,-23.59 40.79,-23.66 41.34,-23.72 41.90,-23.75 42.46,-23.77 43.01,-23.76 43.57,-23.73 44.13,-23.68 44.68,-23.61 45.23,-23.52 45.77,-23.41 46.21,-23.31 46.74,-23.17 47.25,-23.01 47.75,-22.85 60.29,-18.64">
            <param key="origId" value="5_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_7" function="internal">
        <lane id=":cluster_0_9.0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.66" length="21.80" width="4.00" shape="45.57,-20.05 34.48,-19.53 34.86,-19.85 35.26,-20.16 35.66,-20.46 36.07,-20.74 36.49,-21.01 36.92,-21.26 37.37,-21.48 37.83,-21.68 38.30,-21.86 38.77,-22.01 39.25,-22.14 39.74,-22.25 40.24,-22.33 40.73,-22.38 41.23,-22.41 41.73,-22.42 42.23,-22.39 42.73,-22.35 43.22,-22.27 43.71,-22.18 44.30,-22.03 44.39,-22.00">
            <param key="origId" value="3_-1"/>
        </lane>
    </edge>
    <edge id=":cluster_0_9.0_8" function="internal">
        <lane id=":cluster_0_9.0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.40" length="29.95" width="4.00" shape="45.93,-21.33 49.47,-34.52 49.08,-34.21 48.69,-33.89 48.32,-33.56 47.95,-33.22 47.58,-32.88 47.22,-32.54 46.87,-32.18 46.52,-31.82 46.18,-31.46 45.84,-31.09 45.51,-30.71 45.19,-30.33 44.87,-29.95 44.55,-29.56 44.24,-29.17 43.93,-28.77 43.32,-27.98 43.02,-27.59 42.70,-27.08 42.49,-26.63 42.35,-26.15 42.27,-25.65 42.26,-25.15 42.32,-24.66 42.45,-24.17 42.64,-23.71 42.89,-23.28 43.20,-22.89 43.56,-22.54 43.96,-22.25 44.50,-21.97 44.59,-21.93">
            <param key="origId" value="6_-1"/>
        </lane>
    </edge>

    <edge id="-0" from="cluster_0_9.0" to="0.end" priority="1" type="driving" shape="59.75,-17.18 73.88,-12.15">
        <lane id="-0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.30" shape="60.30,-18.73 74.43,-13.70" type="driving">
            <param key="origId" value="0_-1"/>
        </lane>
    </edge>
    <edge id="-1" from="cluster_0_9.0" to="1.end" priority="1" type="driving" shape="34.00,-19.20 -6.06,10.72">
        <lane id="-1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="35.20,-17.60 -4.86,12.32" type="driving">
            <param key="origId" value="1_-1"/>
        </lane>
    </edge>
    <edge id="-2" from="cluster_0_9.0" to="2.end" priority="1" type="driving" shape="63.20,-45.40 103.23,-75.37">
        <lane id="-2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.01" width="4.00" shape="62.00,-47.00 102.03,-76.97" type="driving">
            <param key="origId" value="2_-2"/>
        </lane>
    </edge>
    <edge id="-9#0" from="cluster_0_9.0" to="9#1" priority="1" type="driving" shape="59.75,-17.18 59.18,-17.38 58.24,-17.71 57.30,-18.04 56.82,-18.20 55.87,-18.52 54.93,-18.83 53.97,-19.14 53.02,-19.45 52.12,-19.73">
        <lane id="-9#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.10" shape="49.05,-19.04 48.86,-19.11" type="driving">
            <param key="origId" value="9_-1"/>
        </lane>
    </edge>
    <edge id="-9#1" from="9#1" to="cluster_0_9.0" priority="1" type="driving" shape="52.12,-19.73 51.11,-20.04 50.16,-20.33 49.20,-20.62 48.24,-20.90 47.28,-21.18 46.32,-21.45 44.39,-22.00">
        <lane id="-9#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.20" width="3.10" shape="51.52,-18.29 50.66,-18.56 49.71,-18.85 48.76,-19.13 47.81,-19.41 46.85,-19.69 45.90,-19.96 45.57,-20.05" type="driving">
            <param key="origId" value="9_-1"/>
        </lane>
    </edge>
    <edge id="0" from="0.end" to="cluster_0_9.0" priority="1" type="driving" shape="73.88,-12.15 59.75,-17.18">
        <lane id="0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.10" shape="73.36,-10.69 59.23,-15.72" type="driving">
            <param key="origId" value="0_1"/>
        </lane>
    </edge>
    <edge id="1" from="1.end" to="cluster_0_9.0" priority="1" type="driving" shape="-6.06,10.72 34.00,-19.20">
        <lane id="1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="-9.05,6.71 31.01,-23.21" type="driving">
            <param key="origId" value="1_2"/>
        </lane>
        <lane id="1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="3.00" shape="-6.96,9.52 33.10,-20.40" type="driving">
            <param key="origId" value="1_1"/>
        </lane>
    </edge>
    <edge id="2" from="2.end" to="cluster_0_9.0" priority="1" type="driving" shape="105.03,-72.96 65.00,-43.00">
        <lane id="2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="106.23,-71.36 66.20,-41.40" type="driving">
            <param key="origId" value="2_1"/>
        </lane>
    </edge>

    <junction id="0.end" type="priority" x="73.88" y="-12.15" incLanes="-0_0" intLanes=":0.end_0_0" shape="73.88,-12.15 74.99,-15.26 73.88,-12.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1.end" type="priority" x="-6.06" y="10.72" incLanes="-1_0" intLanes=":1.end_0_0" shape="-6.06,10.72 -3.67,13.92 -6.06,10.72">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2.end" type="priority" x="105.03" y="-72.96" incLanes="-2_0" intLanes=":2.end_0_0" shape="105.03,-72.96 100.83,-78.57 103.23,-75.37">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9#1" type="priority" x="52.12" y="-19.73" incLanes="-9#0_0" intLanes=":9#1_0_0" shape="51.34,-16.72 52.27,-19.68 51.97,-19.77 51.06,-16.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_0_9.0" type="priority" x="54.19" y="-24.25" incLanes="0_0 2_0 1_0 1_1 -9#1_0" intLanes=":cluster_0_9.0_0_0 :cluster_0_9.0_1_0 :cluster_0_9.0_2_0 :cluster_0_9.0_3_0 :cluster_0_9.0_4_0 :cluster_0_9.0_5_0 :cluster_0_9.0_9_0 :cluster_0_9.0_7_0 :cluster_0_9.0_8_0" shape="58.71,-14.26 60.86,-20.29 56.97,-22.59 55.73,-25.53 56.66,-28.91 59.24,-32.55 62.99,-36.24 67.40,-39.80 60.80,-48.60 46.59,-21.48 45.63,-18.53 29.81,-24.81 36.39,-16.00 39.55,-17.91 41.03,-18.47 42.46,-18.76 43.83,-18.79 45.14,-18.56 45.99,-21.54 35.56,-24.41 30.15,-25.65 29.76,-25.26 34.39,-23.22 44.04,-19.56">
        <request index="0" response="001110000" foes="101110000" cont="0"/>
        <request index="1" response="110010000" foes="110010000" cont="0"/>
        <request index="2" response="101110000" foes="101110000" cont="0"/>
        <request index="3" response="000000000" foes="001000000" cont="0"/>
        <request index="4" response="000000000" foes="111000111" cont="0"/>
        <request index="5" response="000000000" foes="100000101" cont="0"/>
        <request index="6" response="000011000" foes="100011101" cont="1"/>
        <request index="7" response="000010000" foes="000010010" cont="0"/>
        <request index="8" response="001110001" foes="001110111" cont="0"/>
    </junction>

    <junction id=":cluster_0_9.0_9_0" type="internal" x="37.03" y="-22.70" incLanes=":cluster_0_9.0_6_0 2_0" intLanes=":cluster_0_9.0_0_0 :cluster_0_9.0_2_0 :cluster_0_9.0_3_0 :cluster_0_9.0_4_0 :cluster_0_9.0_8_0"/>

    <connection from="-0" to="0" fromLane="0" toLane="0" via=":0.end_0_0" dir="t" state="M"/>
    <connection from="-1" to="1" fromLane="0" toLane="1" via=":1.end_0_0" dir="t" state="M"/>
    <connection from="-2" to="2" fromLane="0" toLane="0" via=":2.end_0_0" dir="t" state="M"/>
    <connection from="-9#0" to="-9#1" fromLane="0" toLane="0" via=":9#1_0_0" dir="s" state="M"/>
    <connection from="-9#1" to="-1" fromLane="0" toLane="0" shape="33.94,-19.08 34.48,-19.53 34.86,-19.85 35.26,-20.16 35.66,-20.46 36.07,-20.74 36.49,-21.01 36.92,-21.26 37.37,-21.48 37.83,-21.68 38.30,-21.86 38.77,-22.01 39.25,-22.14 39.74,-22.25 40.24,-22.33 40.73,-22.38 41.23,-22.41 41.73,-22.42 42.23,-22.39 42.73,-22.35 43.22,-22.27 43.71,-22.18 44.30,-22.03 44.39,-22.00" via=":cluster_0_9.0_7_0" dir="r" state="m">
        <param key="origId" value="3_-1"/>
    </connection>
    <connection from="-9#1" to="-2" fromLane="0" toLane="0" shape="63.24,-45.48 49.47,-34.52 49.08,-34.21 48.69,-33.89 48.32,-33.56 47.95,-33.22 47.58,-32.88 47.22,-32.54 46.87,-32.18 46.52,-31.82 46.18,-31.46 45.84,-31.09 45.51,-30.71 45.19,-30.33 44.87,-29.95 44.55,-29.56 44.24,-29.17 43.93,-28.77 43.32,-27.98 43.02,-27.59 42.70,-27.08 42.49,-26.63 42.35,-26.15 42.27,-25.65 42.26,-25.15 42.32,-24.66 42.45,-24.17 42.64,-23.71 42.89,-23.28 43.20,-22.89 43.56,-22.54 43.96,-22.25 44.50,-21.97 44.59,-21.93" via=":cluster_0_9.0_8_0" dir="l" state="m">
        <param key="origId" value="6_-1"/>
    </connection>
    <connection from="0" to="-9#0" fromLane="0" toLane="0" via=":cluster_0_9.0_0_0" dir="s" state="m"/>
    <connection from="0" to="-1" fromLane="0" toLane="0" shape="43.97,-20.51 43.90,-20.53 43.36,-20.65 42.96,-20.71 42.54,-20.76 42.12,-20.78 41.70,-20.79 41.29,-20.77 40.87,-20.73 40.46,-20.67 40.05,-20.59 39.65,-20.49 39.26,-20.37 38.87,-20.22 38.49,-20.06 38.12,-19.89 37.76,-19.69 37.41,-19.47 37.07,-19.24 36.72,-18.98 36.38,-18.70 36.03,-18.41 35.68,-18.10 35.16,-17.64" via=":cluster_0_9.0_1_0" dir="r" state="m">
        <param key="origId" value="3_-1"/>
    </connection>
    <connection from="0" to="-2" fromLane="0" toLane="0" shape="43.97,-20.51 43.79,-20.58 43.13,-20.88 42.51,-21.29 41.96,-21.77 41.49,-22.32 41.08,-22.94 40.77,-23.61 40.55,-24.32 40.42,-25.06 40.40,-25.81 40.48,-26.57 40.67,-27.31 40.96,-28.03 41.36,-28.73 41.69,-29.24 42.26,-30.08 42.55,-30.50 42.85,-30.93 43.15,-31.36 43.47,-31.77 43.83,-32.16 44.19,-32.56 44.56,-32.94 44.94,-33.32 45.33,-33.70 45.72,-34.07 46.11,-34.43 46.51,-34.79 46.92,-35.14 47.33,-35.48 47.75,-35.81 48.17,-36.14 62.00,-47.03" via=":cluster_0_9.0_2_0" dir="l" state="m">
        <param key="origId" value="6_-1"/>
    </connection>
    <connection from="1" to="-2" fromLane="0" toLane="0" shape="31.05,-23.15 33.05,-24.65 35.45,-26.45 37.04,-27.65 38.63,-28.86 40.22,-30.06 41.81,-31.27 43.79,-32.79 45.77,-34.31 47.35,-35.53 48.54,-36.45 50.12,-37.67 52.48,-39.51 54.05,-40.74 56.02,-42.28 57.59,-43.52 59.54,-45.06 62.03,-47.04" via=":cluster_0_9.0_5_0" dir="s" state="M">
        <param key="origId" value="7_-1"/>
    </connection>
    <connection from="1" to="-0" fromLane="1" toLane="0" shape="33.11,-20.40 33.65,-20.81 34.09,-21.13 34.55,-21.43 35.03,-21.73 35.51,-22.00 36.01,-22.25 36.51,-22.49 37.03,-22.70 37.55,-22.90 38.07,-23.08 38.61,-23.24 39.15,-23.37 39.69,-23.49 40.24,-23.59 40.79,-23.66 41.34,-23.72 41.90,-23.75 42.46,-23.77 43.01,-23.76 43.57,-23.73 44.13,-23.68 44.68,-23.61 45.23,-23.52 45.77,-23.41 46.21,-23.31 46.74,-23.17 47.25,-23.01 47.75,-22.85 60.29,-18.64" via=":cluster_0_9.0_6_0" dir="l" state="m">
        <param key="origId" value="5_-1"/>
    </connection>
    <connection from="2" to="-0" fromLane="0" toLane="0" shape="66.20,-41.40 64.18,-39.92 63.79,-39.63 63.40,-39.34 63.01,-39.05 62.64,-38.76 62.27,-38.46 61.90,-38.17 61.55,-37.87 61.21,-37.57 60.88,-37.26 60.56,-36.95 60.25,-36.63 59.96,-36.30 59.67,-35.96 59.39,-35.62 59.13,-35.27 58.88,-34.91 58.64,-34.54 58.41,-34.16 58.19,-33.78 57.98,-33.39 57.79,-32.99 57.60,-32.59 57.44,-32.18 57.28,-31.77 57.14,-31.35 57.01,-30.93 56.89,-30.50 56.78,-30.07 56.69,-29.63 56.62,-29.20 56.55,-28.76 56.51,-28.32 56.47,-27.88 56.45,-27.43 56.44,-26.99 56.45,-26.55 56.47,-26.10 56.50,-25.66 56.55,-25.22 56.61,-24.78 56.69,-24.34 56.77,-23.90 56.88,-23.46 57.02,-22.91 57.15,-22.46 57.27,-22.03 57.41,-21.63 57.56,-21.26 57.74,-20.88 57.77,-20.83 57.98,-20.48 58.19,-20.19 58.43,-19.92 58.69,-19.67 58.97,-19.45 59.27,-19.24 59.58,-19.06 59.92,-18.90 60.33,-18.74" via=":cluster_0_9.0_3_0" dir="r" state="M">
        <param key="origId" value="4_-1"/>
    </connection>
    <connection from="2" to="-1" fromLane="0" toLane="0" shape="66.20,-41.40 63.00,-39.00 61.40,-37.80 59.41,-36.30 57.42,-34.79 55.43,-33.28 53.85,-32.07 52.26,-30.86 50.68,-29.64 48.70,-28.11 47.52,-27.20 46.34,-26.28 44.77,-25.05 43.59,-24.12 42.02,-22.89 40.45,-21.65 38.89,-20.41 37.33,-19.17 35.22,-17.49" via=":cluster_0_9.0_4_0" dir="s" state="M">
        <param key="origId" value="8_-1"/>
    </connection>

    <connection from=":0.end_0" to="0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1.end_0" to="1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2.end_0" to="2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":9#1_0" to="-9#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_0_9.0_0" to="-9#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_0_9.0_1" to="-1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_0_9.0_2" to="-2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_0_9.0_3" to="-0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_0_9.0_4" to="-1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_0_9.0_5" to="-2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_0_9.0_6" to="-0" fromLane="0" toLane="0" via=":cluster_0_9.0_9_0" dir="l" state="m"/>
    <connection from=":cluster_0_9.0_9" to="-0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_0_9.0_7" to="-1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_0_9.0_8" to="-2" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
