<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T19:35:04.171970+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="heckstrasse.nod.xml"/>
        <edge-files value="heckstrasse.edg.xml"/>
        <connection-files value="heckstrasse.con.xml"/>
    </input>

    <output>
        <output-file value="heckstrasse.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-6.06,-75.37,105.03,10.72" origBoundary="-6.06,-72.96,105.03,10.72" projParameter="!"/>

    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.23" length="24.88" width="3.75" shape="59.23,-15.72 57.37,-16.36 55.58,-16.95 53.85,-17.47 52.19,-17.93 50.59,-18.33 49.06,-18.67 47.60,-18.95 46.20,-19.17 44.87,-19.33 43.61,-19.43 42.41,-19.47 41.28,-19.45 40.21,-19.37 39.21,-19.22 38.28,-19.02 37.41,-18.76 36.61,-18.43 35.87,-18.05 35.20,-17.60"/>
    </edge>
    <edge id=":j3_1" function="internal">
        <lane id=":j3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.34" length="40.89" width="3.75" shape="59.23,-15.72 56.81,-16.72 54.75,-17.85 53.02,-19.12 51.61,-20.50 50.52,-21.99 49.74,-23.56 49.24,-25.22 49.03,-26.94 49.09,-28.73 49.40,-30.55 49.97,-32.41 50.77,-34.29 51.79,-36.17 53.02,-38.06 54.46,-39.92 56.09,-41.76 57.89,-43.56 59.87,-45.31 62.00,-47.00"/>
    </edge>
    <edge id=":j3_2" function="internal">
        <lane id=":j3_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.19" length="27.73" width="3.30" shape="66.20,-41.40 65.80,-41.10 65.39,-40.80 64.99,-40.50 64.59,-40.20 64.19,-39.89 63.79,-39.59 63.39,-39.28 63.00,-38.97 62.61,-38.65 62.23,-38.33 61.85,-38.00 61.48,-37.67 61.11,-37.32 60.76,-36.97 60.42,-36.61 60.08,-36.24 59.76,-35.86 59.45,-35.47 59.15,-35.07 58.87,-34.66 58.60,-34.24 58.35,-33.81 58.11,-33.37 57.89,-32.93 57.69,-32.47 57.49,-32.01 57.32,-31.55 57.16,-31.07 57.02,-30.60 56.90,-30.11 56.79,-29.63 56.70,-29.14 56.63,-28.65 56.57,-28.15 56.53,-27.66 56.51,-27.16 56.51,-26.66 56.52,-26.16 56.55,-25.67 56.60,-25.17 56.66,-24.68 56.74,-24.18 56.84,-23.70 56.95,-23.21 57.09,-22.74 57.25,-22.27 57.43,-21.82 57.65,-21.39 57.89,-20.97 58.15,-20.58 58.45,-20.21 58.77,-19.87 59.12,-19.55 59.49,-19.25 59.88,-18.98 60.30,-18.73"/>
    </edge>
    <edge id=":j3_3" function="internal">
        <lane id=":j3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.08" width="3.75" shape="66.20,-41.40 65.80,-41.10 65.40,-40.80 65.01,-40.51 64.61,-40.21 64.21,-39.91 63.82,-39.62 63.42,-39.32 63.03,-39.02 62.63,-38.72 62.24,-38.43 61.84,-38.13 61.45,-37.83 61.05,-37.54 60.66,-37.24 60.26,-36.94 59.87,-36.64 59.47,-36.35 59.08,-36.05 58.68,-35.75 58.29,-35.45 57.89,-35.15 57.50,-34.85 57.11,-34.55 56.71,-34.25 56.32,-33.96 55.93,-33.66 55.53,-33.36 55.14,-33.06 54.75,-32.76 54.35,-32.46 53.96,-32.16 53.57,-31.86 53.17,-31.56 52.78,-31.26 52.39,-30.95 52.00,-30.65 51.60,-30.35 51.21,-30.05 50.82,-29.75 50.43,-29.45 50.04,-29.15 49.64,-28.84 49.25,-28.54 48.86,-28.24 48.47,-27.94 48.08,-27.63 47.69,-27.33 47.30,-27.03 46.91,-26.72 46.52,-26.42 46.13,-26.11 45.74,-25.81 45.35,-25.51 44.96,-25.20 44.57,-24.90 44.18,-24.59 43.79,-24.28 43.40,-23.98 43.02,-23.67 42.63,-23.37 42.24,-23.06 41.85,-22.76 41.46,-22.45 41.07,-22.14 40.69,-21.84 40.30,-21.53 39.91,-21.22 39.52,-20.92 39.13,-20.61 38.74,-20.31 38.35,-20.00 37.96,-19.70 37.57,-19.40 37.18,-19.10 36.79,-18.80 36.39,-18.50 35.99,-18.20 35.60,-17.90 35.20,-17.60"/>
    </edge>
    <edge id=":j3_4" function="internal">
        <lane id=":j3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.07" width="3.75" shape="31.01,-23.21 31.41,-23.50 31.81,-23.80 32.21,-24.09 32.61,-24.38 33.01,-24.67 33.41,-24.97 33.81,-25.26 34.21,-25.55 34.60,-25.85 35.00,-26.14 35.40,-26.44 35.79,-26.74 36.19,-27.03 36.58,-27.33 36.97,-27.63 37.37,-27.93 37.76,-28.23 38.16,-28.52 38.55,-28.82 38.95,-29.12 39.34,-29.42 39.73,-29.72 40.13,-30.02 40.52,-30.32 40.91,-30.62 41.31,-30.92 41.70,-31.22 42.09,-31.52 42.49,-31.82 42.88,-32.12 43.27,-32.42 43.66,-32.72 44.05,-33.02 44.45,-33.32 44.84,-33.62 45.23,-33.92 45.62,-34.22 46.01,-34.53 46.41,-34.83 46.80,-35.13 47.19,-35.43 47.58,-35.73 47.97,-36.04 48.36,-36.34 48.75,-36.64 49.14,-36.94 49.53,-37.25 49.93,-37.55 50.32,-37.85 50.71,-38.16 51.10,-38.46 51.49,-38.76 51.88,-39.07 52.27,-39.37 52.66,-39.68 53.05,-39.98 53.43,-40.28 53.82,-40.59 54.21,-40.89 54.60,-41.20 54.99,-41.50 55.38,-41.81 55.77,-42.11 56.16,-42.42 56.55,-42.72 56.94,-43.03 57.32,-43.34 57.71,-43.64 58.10,-43.95 58.49,-44.25 58.88,-44.56 59.26,-44.87 59.65,-45.17 60.04,-45.48 60.43,-45.78 60.82,-46.09 61.21,-46.39 61.61,-46.70 62.00,-47.00"/>
    </edge>
    <edge id=":j3_5" function="internal">
        <lane id=":j3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="4.76" width="3.30" shape="33.10,-20.40 33.51,-20.68 33.92,-20.95 34.34,-21.22 34.76,-21.48 35.19,-21.72 35.62,-21.96 36.06,-22.18 36.51,-22.39 36.96,-22.58 37.25,-22.69"/>
    </edge>
    <edge id=":j3_6" function="internal">
        <lane id=":j3_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="23.91" width="3.30" shape="37.25,-22.69 37.42,-22.76 37.88,-22.92 38.35,-23.07 38.83,-23.20 39.30,-23.32 39.79,-23.42 40.27,-23.50 40.76,-23.57 41.25,-23.62 41.74,-23.65 42.23,-23.67 42.72,-23.67 43.21,-23.66 43.70,-23.63 44.19,-23.58 44.68,-23.52 45.17,-23.44 45.65,-23.35 46.13,-23.25 46.62,-23.14 47.09,-23.02 47.57,-22.89 48.05,-22.75 48.52,-22.61 48.99,-22.46 49.47,-22.31 49.94,-22.15 50.41,-22.00 50.88,-21.84 51.35,-21.69 51.82,-21.54 52.29,-21.38 52.76,-21.23 53.23,-21.07 53.71,-20.92 54.18,-20.76 54.65,-20.61 55.12,-20.45 55.59,-20.30 56.06,-20.14 56.53,-19.99 57.00,-19.83 57.47,-19.68 57.94,-19.52 58.42,-19.37 58.89,-19.21 59.36,-19.05 59.83,-18.89 60.30,-18.73"/>
    </edge>

    <edge id="e0" from="j0" to="j3" priority="1" shape="73.88,-12.15 59.75,-17.18 59.18,-17.38 58.24,-17.71 57.30,-18.04 56.82,-18.20 55.87,-18.52 54.93,-18.83 53.97,-19.14 53.02,-19.45 52.12,-19.73 51.11,-20.04 50.16,-20.33 49.20,-20.62 48.24,-20.90 47.28,-21.18 46.32,-21.45 44.39,-22.00">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.10" shape="73.36,-10.69 59.23,-15.72"/>
    </edge>
    <edge id="e0r" from="j3" to="j0" priority="1" shape="59.75,-17.18 73.88,-12.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.30" shape="60.30,-18.73 74.43,-13.70"/>
    </edge>
    <edge id="e1" from="j1" to="j3" priority="3" shape="-6.06,10.72 34.00,-19.20">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="3.75" customShape="1" shape="-9.05,6.71 31.01,-23.21"/>
        <lane id="e1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="3.00" customShape="1" shape="-7.03,9.42 33.03,-20.50"/>
    </edge>
    <edge id="e1r" from="j3" to="j1" priority="3" shape="34.00,-19.20 -6.06,10.72">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="3.75" customShape="1" shape="35.20,-17.60 -4.86,12.32"/>
    </edge>
    <edge id="e2" from="j2" to="j3" priority="3" shape="105.03,-72.96 65.00,-43.00">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.01" width="3.75" customShape="1" shape="106.23,-71.36 66.20,-41.40"/>
    </edge>
    <edge id="e2r" from="j3" to="j2" priority="3" shape="63.20,-45.40 103.23,-75.37">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.01" width="3.75" customShape="1" shape="62.00,-47.00 102.03,-76.97"/>
    </edge>

    <junction id="j0" type="dead_end" x="73.88" y="-12.15" incLanes="e0r_0" intLanes="" shape="73.88,-12.15 74.99,-15.26 73.88,-12.15"/>
    <junction id="j1" type="dead_end" x="-6.06" y="10.72" incLanes="e1r_0" intLanes="" shape="-6.13,10.62 -3.74,13.82 -5.99,10.82"/>
    <junction id="j2" type="dead_end" x="105.03" y="-72.96" incLanes="e2r_0" intLanes="" shape="105.10,-72.86 100.90,-78.47 103.15,-75.47"/>
    <junction id="j3" type="priority" x="54.19" y="-24.25" incLanes="e0_0 e2_0 e1_0 e1_1" intLanes=":j3_0_0 :j3_1_0 :j3_2_0 :j3_3_0 :j3_4_0 :j3_6_0" shape="58.71,-14.26 60.86,-20.29 56.95,-22.60 55.69,-25.55 56.59,-28.96 59.16,-32.61 62.90,-36.32 67.32,-39.90 60.88,-48.50 29.89,-24.71 36.32,-16.10 38.49,-17.20 41.28,-17.74 44.70,-17.71 48.74,-17.13 53.41,-15.97">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":j3_6_0" type="internal" x="37.25" y="-22.69" incLanes=":j3_5_0 e2_0" intLanes=":j3_1_0 :j3_2_0 :j3_3_0"/>

    <connection from="e0" to="e1r" fromLane="0" toLane="0" speed="5.23" via=":j3_0_0" dir="r" state="m"/>
    <connection from="e0" to="e2r" fromLane="0" toLane="0" speed="5.34" via=":j3_1_0" dir="l" state="m"/>
    <connection from="e1" to="e2r" fromLane="0" toLane="0" shape="31.01,-23.21 31.41,-23.50 31.81,-23.80 32.21,-24.09 32.61,-24.38 33.01,-24.67 33.41,-24.97 33.81,-25.26 34.21,-25.55 34.60,-25.85 35.00,-26.14 35.40,-26.44 35.79,-26.74 36.19,-27.03 36.58,-27.33 36.97,-27.63 37.37,-27.93 37.76,-28.23 38.16,-28.52 38.55,-28.82 38.95,-29.12 39.34,-29.42 39.73,-29.72 40.13,-30.02 40.52,-30.32 40.91,-30.62 41.31,-30.92 41.70,-31.22 42.09,-31.52 42.49,-31.82 42.88,-32.12 43.27,-32.42 43.66,-32.72 44.05,-33.02 44.45,-33.32 44.84,-33.62 45.23,-33.92 45.62,-34.22 46.01,-34.53 46.41,-34.83 46.80,-35.13 47.19,-35.43 47.58,-35.73 47.97,-36.04 48.36,-36.34 48.75,-36.64 49.14,-36.94 49.53,-37.25 49.93,-37.55 50.32,-37.85 50.71,-38.16 51.10,-38.46 51.49,-38.76 51.88,-39.07 52.27,-39.37 52.66,-39.68 53.05,-39.98 53.43,-40.28 53.82,-40.59 54.21,-40.89 54.60,-41.20 54.99,-41.50 55.38,-41.81 55.77,-42.11 56.16,-42.42 56.55,-42.72 56.94,-43.03 57.32,-43.34 57.71,-43.64 58.10,-43.95 58.49,-44.25 58.88,-44.56 59.26,-44.87 59.65,-45.17 60.04,-45.48 60.43,-45.78 60.82,-46.09 61.21,-46.39 61.61,-46.70 62.00,-47.00" via=":j3_4_0" dir="s" state="M"/>
    <connection from="e1" to="e0r" fromLane="1" toLane="0" speed="6.52" shape="33.10,-20.40 33.51,-20.68 33.92,-20.95 34.34,-21.22 34.76,-21.48 35.19,-21.72 35.62,-21.96 36.06,-22.18 36.51,-22.39 36.96,-22.58 37.42,-22.76 37.88,-22.92 38.35,-23.07 38.83,-23.20 39.30,-23.32 39.79,-23.42 40.27,-23.50 40.76,-23.57 41.25,-23.62 41.74,-23.65 42.23,-23.67 42.72,-23.67 43.21,-23.66 43.70,-23.63 44.19,-23.58 44.68,-23.52 45.17,-23.44 45.65,-23.35 46.13,-23.25 46.62,-23.14 47.09,-23.02 47.57,-22.89 48.05,-22.75 48.52,-22.61 48.99,-22.46 49.47,-22.31 49.94,-22.15 50.41,-22.00 50.88,-21.84 51.35,-21.69 51.82,-21.54 52.29,-21.38 52.76,-21.23 53.23,-21.07 53.71,-20.92 54.18,-20.76 54.65,-20.61 55.12,-20.45 55.59,-20.30 56.06,-20.14 56.53,-19.99 57.00,-19.83 57.47,-19.68 57.94,-19.52 58.42,-19.37 58.89,-19.21 59.36,-19.05 59.83,-18.89 60.30,-18.73" via=":j3_5_0" dir="l" state="m"/>
    <connection from="e2" to="e0r" fromLane="0" toLane="0" speed="4.19" shape="66.20,-41.40 65.80,-41.10 65.39,-40.80 64.99,-40.50 64.59,-40.20 64.19,-39.89 63.79,-39.59 63.39,-39.28 63.00,-38.97 62.61,-38.65 62.23,-38.33 61.85,-38.00 61.48,-37.67 61.11,-37.32 60.76,-36.97 60.42,-36.61 60.08,-36.24 59.76,-35.86 59.45,-35.47 59.15,-35.07 58.87,-34.66 58.60,-34.24 58.35,-33.81 58.11,-33.37 57.89,-32.93 57.69,-32.47 57.49,-32.01 57.32,-31.55 57.16,-31.07 57.02,-30.60 56.90,-30.11 56.79,-29.63 56.70,-29.14 56.63,-28.65 56.57,-28.15 56.53,-27.66 56.51,-27.16 56.51,-26.66 56.52,-26.16 56.55,-25.67 56.60,-25.17 56.66,-24.68 56.74,-24.18 56.84,-23.70 56.95,-23.21 57.09,-22.74 57.25,-22.27 57.43,-21.82 57.65,-21.39 57.89,-20.97 58.15,-20.58 58.45,-20.21 58.77,-19.87 59.12,-19.55 59.49,-19.25 59.88,-18.98 60.30,-18.73" via=":j3_2_0" dir="r" state="M"/>
    <connection from="e2" to="e1r" fromLane="0" toLane="0" shape="66.20,-41.40 65.80,-41.10 65.40,-40.80 65.01,-40.51 64.61,-40.21 64.21,-39.91 63.82,-39.62 63.42,-39.32 63.03,-39.02 62.63,-38.72 62.24,-38.43 61.84,-38.13 61.45,-37.83 61.05,-37.54 60.66,-37.24 60.26,-36.94 59.87,-36.64 59.47,-36.35 59.08,-36.05 58.68,-35.75 58.29,-35.45 57.89,-35.15 57.50,-34.85 57.11,-34.55 56.71,-34.25 56.32,-33.96 55.93,-33.66 55.53,-33.36 55.14,-33.06 54.75,-32.76 54.35,-32.46 53.96,-32.16 53.57,-31.86 53.17,-31.56 52.78,-31.26 52.39,-30.95 52.00,-30.65 51.60,-30.35 51.21,-30.05 50.82,-29.75 50.43,-29.45 50.04,-29.15 49.64,-28.84 49.25,-28.54 48.86,-28.24 48.47,-27.94 48.08,-27.63 47.69,-27.33 47.30,-27.03 46.91,-26.72 46.52,-26.42 46.13,-26.11 45.74,-25.81 45.35,-25.51 44.96,-25.20 44.57,-24.90 44.18,-24.59 43.79,-24.28 43.40,-23.98 43.02,-23.67 42.63,-23.37 42.24,-23.06 41.85,-22.76 41.46,-22.45 41.07,-22.14 40.69,-21.84 40.30,-21.53 39.91,-21.22 39.52,-20.92 39.13,-20.61 38.74,-20.31 38.35,-20.00 37.96,-19.70 37.57,-19.40 37.18,-19.10 36.79,-18.80 36.39,-18.50 35.99,-18.20 35.60,-17.90 35.20,-17.60" via=":j3_3_0" dir="s" state="M"/>

    <connection from=":j3_0" to="e1r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j3_1" to="e2r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j3_2" to="e0r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j3_3" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_4" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_5" to="e0r" fromLane="0" toLane="0" via=":j3_6_0" dir="l" state="m"/>
    <connection from=":j3_6" to="e0r" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
