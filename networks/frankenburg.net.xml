<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-25T08:06:00.884976+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="frankenburg.nod.xml"/>
        <edge-files value="frankenburg.edg.xml"/>
        <connection-files value="frankenburg.con.xml"/>
    </input>

    <output>
        <output-file value="frankenburg.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-110.86,-177.00,222.09,88.39" origBoundary="-110.86,-177.00,222.09,88.39" projParameter="!"/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="11.17" width="3.00" shape="57.11,-26.43 56.63,-26.54 56.15,-26.64 55.68,-26.73 55.20,-26.80 54.73,-26.85 54.26,-26.87 53.80,-26.87 53.34,-26.81 52.88,-26.71 52.43,-26.56 52.01,-26.37 51.61,-26.15 51.24,-25.90 50.89,-25.62 50.54,-25.33 50.20,-25.02 49.87,-24.71 49.53,-24.38 49.20,-24.06 48.89,-23.71 48.60,-23.36 48.32,-23.00 48.04,-22.63 47.77,-22.26"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.77" length="18.96" width="3.00" shape="57.11,-26.43 56.62,-26.52 56.13,-26.62 55.64,-26.71 55.15,-26.81 54.66,-26.91 54.17,-27.00 53.68,-27.10 53.19,-27.20 52.71,-27.30 52.22,-27.40 51.73,-27.50 51.24,-27.60 50.75,-27.70 50.26,-27.80 49.77,-27.90 49.28,-28.00 48.80,-28.10 48.31,-28.19 47.82,-28.29 47.33,-28.39 46.84,-28.49 46.35,-28.59 45.86,-28.69 45.38,-28.80 44.89,-28.91 44.40,-29.01 43.92,-29.13 43.43,-29.24 42.95,-29.36 42.47,-29.48 41.98,-29.61 41.50,-29.74 41.02,-29.87 40.54,-30.01 40.06,-30.14 39.58,-30.28 39.10,-30.41 38.62,-30.55"/>
    </edge>
    <edge id=":j0_2" function="internal">
        <lane id=":j0_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.90" length="18.88" width="3.00" shape="57.11,-26.43 56.63,-26.54 56.16,-26.65 55.69,-26.76 55.22,-26.88 54.75,-27.00 54.28,-27.12 53.82,-27.24 53.35,-27.36 52.88,-27.48 52.42,-27.60 51.95,-27.72 51.49,-27.84 51.02,-27.97 50.57,-28.11 50.12,-28.27 49.67,-28.43 49.24,-28.62 48.82,-28.82 48.41,-29.05 48.02,-29.29 47.64,-29.57 47.29,-29.88 46.97,-30.20 46.67,-30.56 46.39,-30.93 46.15,-31.33 45.93,-31.74 45.74,-32.17 45.61,-32.61 45.51,-33.05 45.46,-33.50 45.45,-33.95 45.48,-34.40 45.54,-34.85 45.63,-35.30 45.74,-35.76 45.87,-36.22 46.01,-36.67 46.17,-37.13 46.34,-37.59"/>
    </edge>
    <edge id=":j0_3" function="internal">
        <lane id=":j0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.08" length="15.38" width="3.00" shape="49.32,-37.16 49.10,-36.74 48.89,-36.31 48.69,-35.89 48.51,-35.47 48.36,-35.05 48.22,-34.63 48.12,-34.22 48.07,-33.80 48.06,-33.39 48.11,-32.99 48.22,-32.59 48.38,-32.21 48.60,-31.85 48.86,-31.51 49.17,-31.20 49.51,-30.94 49.88,-30.71 50.27,-30.52 50.69,-30.37 51.12,-30.25 51.57,-30.16 52.03,-30.10 52.49,-30.07 52.96,-30.05 53.44,-30.06 53.92,-30.08 54.39,-30.11 54.87,-30.14 55.35,-30.17 55.83,-30.19 56.31,-30.20 56.79,-30.20 57.27,-30.20 57.75,-30.18"/>
    </edge>
    <edge id=":j0_4" function="internal">
        <lane id=":j0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.20" length="15.01" width="3.00" shape="49.32,-37.16 49.17,-36.39 49.04,-35.61 48.94,-34.83 48.86,-34.04 48.80,-33.25 48.76,-32.46 48.73,-31.66 48.70,-30.87 48.68,-30.07 48.66,-29.28 48.62,-28.49 48.58,-27.70 48.52,-26.91 48.45,-26.12 48.35,-25.35 48.22,-24.57 48.07,-23.81 47.87,-23.05 47.64,-22.30"/>
    </edge>
    <edge id=":j0_5" function="internal">
        <lane id=":j0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.33" length="14.55" width="3.00" shape="49.32,-37.16 49.09,-36.26 48.82,-35.41 48.52,-34.63 48.17,-33.91 47.79,-33.25 47.38,-32.65 46.92,-32.12 46.43,-31.65 45.91,-31.24 45.34,-30.89 44.74,-30.61 44.11,-30.38 43.43,-30.22 42.72,-30.12 41.97,-30.08 41.19,-30.11 40.37,-30.19 39.51,-30.34 38.62,-30.55"/>
    </edge>
    <edge id=":j0_6" function="internal">
        <lane id=":j0_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="9.36" width="3.00" shape="39.38,-33.45 39.97,-33.31 40.53,-33.21 41.06,-33.16 41.58,-33.14 42.06,-33.16 42.53,-33.22 42.97,-33.32 43.38,-33.45 43.77,-33.63 44.14,-33.85 44.48,-34.11 44.80,-34.40 45.09,-34.74 45.36,-35.12 45.61,-35.53 45.83,-35.99 46.02,-36.48 46.20,-37.01 46.34,-37.59"/>
    </edge>
    <edge id=":j0_7" function="internal">
        <lane id=":j0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.67" width="3.00" shape="39.38,-33.45 39.86,-33.33 40.34,-33.22 40.82,-33.10 41.30,-32.99 41.78,-32.88 42.26,-32.78 42.74,-32.68 43.22,-32.58 43.70,-32.49 44.18,-32.40 44.66,-32.31 45.15,-32.22 45.63,-32.14 46.11,-32.06 46.60,-31.98 47.08,-31.90 47.57,-31.82 48.05,-31.74 48.54,-31.66 49.02,-31.59 49.50,-31.51 49.99,-31.43 50.47,-31.35 50.96,-31.28 51.44,-31.20 51.93,-31.12 52.41,-31.04 52.89,-30.97 53.38,-30.89 53.86,-30.81 54.35,-30.73 54.83,-30.66 55.32,-30.58 55.80,-30.50 56.29,-30.42 56.77,-30.34 57.26,-30.26 57.75,-30.18"/>
    </edge>
    <edge id=":j0_8" function="internal">
        <lane id=":j0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.72" length="16.91" width="3.00" shape="39.38,-33.45 39.85,-33.33 40.32,-33.21 40.79,-33.09 41.26,-32.96 41.73,-32.83 42.19,-32.69 42.65,-32.54 43.10,-32.39 43.55,-32.21 43.99,-32.03 44.42,-31.82 44.84,-31.60 45.25,-31.36 45.64,-31.10 46.02,-30.82 46.39,-30.51 46.73,-30.19 47.06,-29.85 47.37,-29.49 47.65,-29.12 47.92,-28.73 48.16,-28.32 48.38,-27.90 48.57,-27.47 48.72,-27.03 48.82,-26.60 48.87,-26.16 48.88,-25.72 48.85,-25.29 48.78,-24.86 48.66,-24.44 48.52,-24.01 48.36,-23.59 48.17,-23.16 47.97,-22.74 47.72,-22.27"/>
    </edge>
    <edge id=":j0_9" function="internal">
        <lane id=":j0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.22" length="13.33" width="3.00" shape="44.86,-23.11 45.11,-23.49 45.34,-23.87 45.54,-24.25 45.73,-24.63 45.89,-25.01 46.02,-25.39 46.10,-25.78 46.14,-26.17 46.12,-26.57 46.05,-26.98 45.92,-27.39 45.75,-27.79 45.54,-28.17 45.31,-28.53 45.04,-28.87 44.74,-29.19 44.42,-29.49 44.08,-29.77 43.71,-30.02 43.33,-30.25 42.93,-30.42 42.52,-30.56 42.11,-30.64 41.68,-30.69 41.26,-30.69 40.83,-30.69 40.39,-30.67 39.95,-30.65 39.51,-30.62 39.07,-30.59 38.62,-30.55"/>
    </edge>
    <edge id=":j0_10" function="internal">
        <lane id=":j0_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="14.59" width="3.00" shape="44.76,-23.14 44.99,-23.89 45.18,-24.64 45.33,-25.39 45.45,-26.14 45.55,-26.90 45.62,-27.65 45.67,-28.41 45.70,-29.17 45.73,-29.93 45.74,-30.69 45.76,-31.45 45.78,-32.22 45.80,-32.98 45.84,-33.75 45.89,-34.51 45.96,-35.28 46.06,-36.05 46.19,-36.82 46.34,-37.59"/>
    </edge>
    <edge id=":j0_11" function="internal">
        <lane id=":j0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.46" length="15.56" width="3.00" shape="44.85,-23.11 45.15,-23.55 45.41,-23.96 45.69,-24.36 45.97,-24.75 46.27,-25.14 46.59,-25.52 46.90,-25.89 47.21,-26.27 47.53,-26.64 47.86,-27.00 48.18,-27.35 48.53,-27.67 48.91,-27.97 49.31,-28.24 49.72,-28.48 50.16,-28.69 50.61,-28.87 51.08,-29.02 51.55,-29.14 52.04,-29.23 52.53,-29.31 53.01,-29.37 53.50,-29.45 53.98,-29.53 54.45,-29.63 54.92,-29.73 55.40,-29.83 55.87,-29.91 56.34,-29.99 56.81,-30.06 57.28,-30.12 57.75,-30.18"/>
    </edge>

    <edge id="e0" from="j1" to="j0" priority="1" shape="-110.86,-71.59 5.16,-40.94 39.00,-32.00">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="155.00" width="3.00" shape="-110.48,-73.04 5.54,-42.39 39.38,-33.45"/>
    </edge>
    <edge id="e0r" from="j0" to="j1" priority="1" shape="39.00,-32.00 5.16,-40.94 -110.86,-71.59">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="155.00" width="3.00" shape="38.62,-30.55 4.78,-39.49 -111.24,-70.14"/>
    </edge>
    <edge id="e1" from="j0" to="j2" priority="1" shape="47.37,-34.81 47.44,-35.30 47.52,-35.80 47.60,-36.29 47.70,-36.78 47.81,-37.27 47.92,-37.75 48.05,-38.24 48.18,-38.72 48.32,-39.20 48.48,-39.67 48.64,-40.15 48.81,-40.62 48.99,-41.08 49.22,-41.64 59.75,-66.50 106.55,-177.00">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="151.88" width="3.00" shape="46.34,-37.59 46.46,-38.11 46.60,-38.63 46.74,-39.13 46.89,-39.65 47.06,-40.15 47.22,-40.64 47.41,-41.15 47.60,-41.64 47.84,-42.22 58.37,-67.08 105.17,-177.58"/>
    </edge>
    <edge id="e1r" from="j2" to="j0" priority="1" shape="106.55,-177.00 59.75,-66.50 49.22,-41.64 48.99,-41.08 48.81,-40.62 48.64,-40.15 48.48,-39.67 48.32,-39.20 48.18,-38.72 48.05,-38.24 47.92,-37.75 47.81,-37.27 47.70,-36.78 47.60,-36.29 47.52,-35.80 47.44,-35.30 47.37,-34.81">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="151.10" width="3.00" shape="107.93,-176.42 61.13,-65.92 50.60,-41.06 50.38,-40.52 50.21,-40.09 50.06,-39.66 49.90,-39.19 49.75,-38.75 49.62,-38.31 49.50,-37.85 49.38,-37.39 49.32,-37.16"/>
    </edge>
    <edge id="e2" from="j3" to="j0" priority="1" shape="222.09,-0.45 103.82,-20.75 57.50,-28.70">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.00" width="3.75" customShape="1" shape="221.70,1.82 103.43,-18.48 57.11,-26.43"/>
    </edge>
    <edge id="e2r" from="j0" to="j3" priority="1" shape="57.50,-28.70 103.82,-20.75 222.09,-0.45">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.00" width="3.00" shape="57.75,-30.18 104.07,-22.23 222.34,-1.93"/>
    </edge>
    <edge id="e3" from="j0" to="j4" priority="1" shape="46.51,-23.74 46.37,-23.26 46.22,-22.78 46.06,-22.31 45.88,-21.84 45.70,-21.38 45.51,-20.91 45.30,-20.46 45.08,-20.01 44.85,-19.57 44.61,-19.13 44.36,-18.69 44.10,-18.27 43.83,-17.85 43.54,-17.44 43.25,-17.03 42.95,-16.63 42.63,-16.24 42.31,-15.86 41.98,-15.49 41.64,-15.12 41.29,-14.77 40.86,-14.35 19.00,6.20 -68.43,88.39">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="160.83" width="3.00" shape="47.64,-22.30 47.47,-21.80 47.28,-21.30 47.09,-20.83 46.89,-20.31 46.65,-19.81 46.42,-19.33 46.17,-18.86 45.92,-18.40 45.65,-17.92 45.37,-17.47 45.07,-17.01 44.76,-16.57 44.46,-16.15 44.13,-15.70 43.78,-15.28 43.44,-14.88 43.09,-14.48 42.72,-14.08 42.34,-13.70 41.90,-13.27 20.03,7.29 -67.40,89.48"/>
    </edge>
    <edge id="e3r" from="j4" to="j0" priority="1" shape="-68.43,88.39 19.00,6.20 40.86,-14.35 41.29,-14.77 41.64,-15.12 41.98,-15.49 42.31,-15.86 42.63,-16.24 42.95,-16.63 43.25,-17.03 43.54,-17.44 43.83,-17.85 44.10,-18.27 44.36,-18.69 44.61,-19.13 44.85,-19.57 45.08,-20.01 45.30,-20.46 45.51,-20.91 45.70,-21.38 45.88,-21.84 46.06,-22.31 46.22,-22.78 46.37,-23.26 46.51,-23.74">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="159.23" width="3.00" shape="-69.46,87.30 17.97,5.11 39.83,-15.44 40.24,-15.84 40.56,-16.16 40.87,-16.50 41.18,-16.84 41.48,-17.20 41.77,-17.56 42.04,-17.91 42.32,-18.31 42.59,-18.69 42.83,-19.07 43.07,-19.46 43.30,-19.86 43.53,-20.28 43.74,-20.69 43.95,-21.11 44.13,-21.51 44.31,-21.93 44.48,-22.38 44.65,-22.82 44.76,-23.14"/>
    </edge>

    <junction id="j0" type="right_before_left" x="48.23" y="-29.17" incLanes="e2_0 e1r_0 e0_0 e3r_0" intLanes=":j0_0_0 :j0_1_0 :j0_2_0 :j0_3_0 :j0_4_0 :j0_5_0 :j0_6_0 :j0_7_0 :j0_8_0 :j0_9_0 :j0_10_0 :j0_11_0" shape="56.79,-24.58 58.01,-31.66 55.52,-32.20 53.55,-32.88 52.10,-33.71 51.16,-34.67 50.74,-35.78 50.81,-36.95 44.85,-37.80 43.89,-35.70 43.13,-35.07 42.19,-34.73 41.07,-34.67 39.77,-34.90 38.23,-29.10 40.15,-28.48 41.64,-27.73 42.70,-26.87 43.33,-25.89 43.54,-24.78 43.32,-23.56 49.08,-21.87 50.51,-23.86 51.66,-24.45 53.08,-24.77 54.80,-24.81">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110011110" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="-110.86" y="-71.59" incLanes="e0r_0" intLanes="" shape="-110.86,-71.59 -111.63,-68.69 -110.86,-71.59"/>
    <junction id="j2" type="dead_end" x="106.55" y="-177.00" incLanes="e1_0" intLanes="" shape="106.55,-177.00 103.79,-178.17 106.55,-177.00"/>
    <junction id="j3" type="dead_end" x="222.09" y="-0.45" incLanes="e2r_0" intLanes="" shape="222.02,-0.03 222.60,-3.41 222.09,-0.45"/>
    <junction id="j4" type="dead_end" x="-68.43" y="88.39" incLanes="e3_0" intLanes="" shape="-68.43,88.39 -66.38,90.58 -68.43,88.39"/>

    <connection from="e0" to="e1" fromLane="0" toLane="0" speed="3.50" via=":j0_6_0" dir="r" state="M"/>
    <connection from="e0" to="e2r" fromLane="0" toLane="0" shape="39.38,-33.45 39.86,-33.33 40.34,-33.22 40.82,-33.10 41.30,-32.99 41.78,-32.88 42.26,-32.78 42.74,-32.68 43.22,-32.58 43.70,-32.49 44.18,-32.40 44.66,-32.31 45.15,-32.22 45.63,-32.14 46.11,-32.06 46.60,-31.98 47.08,-31.90 47.57,-31.82 48.05,-31.74 48.54,-31.66 49.02,-31.59 49.50,-31.51 49.99,-31.43 50.47,-31.35 50.96,-31.28 51.44,-31.20 51.93,-31.12 52.41,-31.04 52.89,-30.97 53.38,-30.89 53.86,-30.81 54.35,-30.73 54.83,-30.66 55.32,-30.58 55.80,-30.50 56.29,-30.42 56.77,-30.34 57.26,-30.26 57.75,-30.18" via=":j0_7_0" dir="s" state="="/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" speed="3.72" shape="39.38,-33.45 39.85,-33.33 40.32,-33.21 40.79,-33.09 41.26,-32.96 41.73,-32.83 42.19,-32.69 42.65,-32.54 43.10,-32.39 43.55,-32.21 43.99,-32.03 44.42,-31.82 44.84,-31.60 45.25,-31.36 45.64,-31.10 46.02,-30.82 46.39,-30.51 46.73,-30.19 47.06,-29.85 47.37,-29.49 47.65,-29.12 47.92,-28.73 48.16,-28.32 48.38,-27.90 48.57,-27.47 48.72,-27.03 48.82,-26.60 48.87,-26.16 48.88,-25.72 48.85,-25.29 48.78,-24.86 48.66,-24.44 48.52,-24.01 48.36,-23.59 48.17,-23.16 47.97,-22.74 47.74,-22.31 47.50,-21.89" via=":j0_8_0" dir="l" state="="/>
    <connection from="e1r" to="e2r" fromLane="0" toLane="0" speed="3.08" shape="49.32,-37.16 49.10,-36.74 48.89,-36.31 48.69,-35.89 48.51,-35.47 48.36,-35.05 48.22,-34.63 48.12,-34.22 48.07,-33.80 48.06,-33.39 48.11,-32.99 48.22,-32.59 48.38,-32.21 48.60,-31.85 48.86,-31.51 49.17,-31.20 49.51,-30.94 49.88,-30.71 50.27,-30.52 50.69,-30.37 51.12,-30.25 51.57,-30.16 52.03,-30.10 52.49,-30.07 52.96,-30.05 53.44,-30.06 53.92,-30.08 54.39,-30.11 54.87,-30.14 55.35,-30.17 55.83,-30.19 56.31,-30.20 56.79,-30.20 57.27,-30.20 57.75,-30.18" via=":j0_3_0" dir="r" state="M"/>
    <connection from="e1r" to="e3" fromLane="0" toLane="0" speed="7.20" via=":j0_4_0" dir="s" state="="/>
    <connection from="e1r" to="e0r" fromLane="0" toLane="0" speed="4.33" via=":j0_5_0" dir="l" state="="/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" speed="3.82" shape="57.11,-26.43 56.63,-26.54 56.15,-26.64 55.68,-26.73 55.20,-26.80 54.73,-26.85 54.26,-26.87 53.80,-26.87 53.34,-26.81 52.88,-26.71 52.43,-26.56 52.01,-26.37 51.61,-26.15 51.24,-25.90 50.89,-25.62 50.54,-25.33 50.20,-25.02 49.87,-24.71 49.53,-24.38 49.20,-24.06 48.89,-23.71 48.60,-23.36 48.32,-23.00 48.04,-22.63 47.77,-22.26 47.50,-21.89" via=":j0_0_0" dir="r" state="M"/>
    <connection from="e2" to="e0r" fromLane="0" toLane="0" speed="13.77" shape="57.11,-26.43 56.62,-26.52 56.13,-26.62 55.64,-26.71 55.15,-26.81 54.66,-26.91 54.17,-27.00 53.68,-27.10 53.19,-27.20 52.71,-27.30 52.22,-27.40 51.73,-27.50 51.24,-27.60 50.75,-27.70 50.26,-27.80 49.77,-27.90 49.28,-28.00 48.80,-28.10 48.31,-28.19 47.82,-28.29 47.33,-28.39 46.84,-28.49 46.35,-28.59 45.86,-28.69 45.38,-28.80 44.89,-28.91 44.40,-29.01 43.92,-29.13 43.43,-29.24 42.95,-29.36 42.47,-29.48 41.98,-29.61 41.50,-29.74 41.02,-29.87 40.54,-30.01 40.06,-30.14 39.58,-30.28 39.10,-30.41 38.62,-30.55" via=":j0_1_0" dir="s" state="="/>
    <connection from="e2" to="e1" fromLane="0" toLane="0" speed="3.90" shape="57.11,-26.43 56.63,-26.54 56.16,-26.65 55.69,-26.76 55.22,-26.88 54.75,-27.00 54.28,-27.12 53.82,-27.24 53.35,-27.36 52.88,-27.48 52.42,-27.60 51.95,-27.72 51.49,-27.84 51.02,-27.97 50.57,-28.11 50.12,-28.27 49.67,-28.43 49.24,-28.62 48.82,-28.82 48.41,-29.05 48.02,-29.29 47.64,-29.57 47.29,-29.88 46.97,-30.20 46.67,-30.56 46.39,-30.93 46.15,-31.33 45.93,-31.74 45.74,-32.17 45.61,-32.61 45.51,-33.05 45.46,-33.50 45.45,-33.95 45.48,-34.40 45.54,-34.85 45.63,-35.30 45.74,-35.76 45.87,-36.22 46.01,-36.67 46.17,-37.13 46.34,-37.59" via=":j0_2_0" dir="l" state="="/>
    <connection from="e3r" to="e0r" fromLane="0" toLane="0" speed="3.22" shape="44.62,-22.74 44.87,-23.12 45.11,-23.49 45.34,-23.87 45.54,-24.25 45.73,-24.63 45.89,-25.01 46.02,-25.39 46.10,-25.78 46.14,-26.17 46.12,-26.57 46.05,-26.98 45.92,-27.39 45.75,-27.79 45.54,-28.17 45.31,-28.53 45.04,-28.87 44.74,-29.19 44.42,-29.49 44.08,-29.77 43.71,-30.02 43.33,-30.25 42.93,-30.42 42.52,-30.56 42.11,-30.64 41.68,-30.69 41.26,-30.69 40.83,-30.69 40.39,-30.67 39.95,-30.65 39.51,-30.62 39.07,-30.59 38.62,-30.55" via=":j0_9_0" dir="r" state="M"/>
    <connection from="e3r" to="e1" fromLane="0" toLane="0" speed="6.95" via=":j0_10_0" dir="s" state="="/>
    <connection from="e3r" to="e2r" fromLane="0" toLane="0" speed="4.46" shape="44.62,-22.74 44.88,-23.15 45.15,-23.55 45.41,-23.96 45.69,-24.36 45.97,-24.75 46.27,-25.14 46.59,-25.52 46.90,-25.89 47.21,-26.27 47.53,-26.64 47.86,-27.00 48.18,-27.35 48.53,-27.67 48.91,-27.97 49.31,-28.24 49.72,-28.48 50.16,-28.69 50.61,-28.87 51.08,-29.02 51.55,-29.14 52.04,-29.23 52.53,-29.31 53.01,-29.37 53.50,-29.45 53.98,-29.53 54.45,-29.63 54.92,-29.73 55.40,-29.83 55.87,-29.91 56.34,-29.99 56.81,-30.06 57.28,-30.12 57.75,-30.18" via=":j0_11_0" dir="l" state="="/>

    <connection from=":j0_0" to="e3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_1" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_2" to="e1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_3" to="e2r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_4" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_5" to="e0r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_6" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_7" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_8" to="e3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_9" to="e0r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_10" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_11" to="e2r" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
