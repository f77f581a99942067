<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T15:02:52.093021+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/networks/src/bendplatz/bendplatz.nod.xml"/>
        <edge-files value="/work/main/networks/src/bendplatz/bendplatz.edg.xml"/>
        <connection-files value="/work/main/networks/src/bendplatz/bendplatz.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/.bendplatz.net.xml.azmgh9wz.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="28.01,-66.87,83.99,0.40" origBoundary="28.01,-66.87,83.99,0.40" projParameter="!"/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.42" length="17.18" width="3.00" shape="64.19,-19.84 63.81,-20.28 63.51,-20.61 63.22,-20.91 62.91,-21.20 62.59,-21.48 62.25,-21.74 61.91,-21.98 61.55,-22.21 61.19,-22.43 60.81,-22.62 60.40,-22.81 59.97,-23.01 59.53,-23.19 59.12,-23.36 58.72,-23.51 58.32,-23.63 57.91,-23.73 57.50,-23.82 57.08,-23.89 56.66,-23.93 56.23,-23.96 55.81,-23.96 55.38,-23.95 54.96,-23.92 54.54,-23.86 54.12,-23.79 53.71,-23.70 53.29,-23.59 52.89,-23.45 52.49,-23.30 52.10,-23.13 51.71,-22.95 51.34,-22.74 50.98,-22.52 50.62,-22.28 50.28,-22.02 49.95,-21.75 49.63,-21.46 49.30,-21.13 49.12,-20.97"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.21" width="3.50" shape="64.19,-19.84 60.56,-23.98 60.22,-24.36 59.88,-24.75 59.55,-25.15 59.22,-25.54 58.90,-25.94 58.58,-26.34 58.26,-26.74 57.94,-27.14 57.63,-27.55 57.32,-27.96 57.01,-28.37 56.71,-28.78 56.40,-29.20 56.11,-29.61 55.50,-30.47 55.22,-30.87 54.93,-31.26 54.64,-31.66 54.35,-32.05 54.06,-32.44 53.76,-32.83 53.46,-33.22 53.16,-33.60 52.86,-33.98 52.55,-34.37 52.24,-34.74 51.93,-35.12 51.62,-35.50 51.30,-35.87 50.98,-36.24 50.66,-36.61 50.34,-36.97 50.01,-37.34 49.69,-37.70 49.36,-38.06 49.02,-38.42 48.69,-38.78 48.35,-39.13 48.01,-39.48 47.67,-39.83 47.32,-40.18 46.80,-40.73"/>
    </edge>
    <edge id=":j0_2" function="internal">
        <lane id=":j0_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.11" length="30.67" width="3.00" shape="64.19,-19.84 59.83,-24.27 59.46,-24.66 59.09,-25.08 58.71,-25.54 58.36,-26.02 58.03,-26.52 57.72,-27.04 57.44,-27.57 57.18,-28.11 56.95,-28.66 56.74,-29.23 56.57,-29.80 56.42,-30.38 56.29,-30.97 56.20,-31.56 56.13,-32.16 56.09,-32.76 56.08,-33.36 56.10,-33.96 56.15,-34.56 56.22,-35.15 56.32,-35.74 56.45,-36.33 56.61,-36.91 56.80,-37.47 57.01,-38.03 57.25,-38.58 57.51,-39.12 57.80,-39.64 58.11,-40.14 58.44,-40.63 58.80,-41.11 59.18,-41.56 59.56,-41.97 59.92,-42.36 62.88,-45.50"/>
    </edge>
    <edge id=":j0_3" function="internal">
        <lane id=":j0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.61" length="23.29" width="3.50" shape="67.17,-41.67 63.54,-37.64 63.23,-37.29 62.94,-36.94 62.66,-36.59 62.41,-36.25 62.18,-35.91 61.98,-35.56 61.80,-35.20 61.64,-34.84 61.50,-34.46 61.38,-34.08 61.28,-33.69 61.21,-33.30 61.15,-32.90 61.12,-32.50 61.12,-32.10 61.14,-31.70 61.18,-31.30 61.24,-30.91 61.32,-30.52 61.43,-30.13 61.56,-29.75 61.71,-29.38 61.88,-29.02 62.08,-28.67 62.29,-28.32 62.54,-27.96 62.76,-27.67 66.81,-22.15"/>
    </edge>
    <edge id=":j0_4" function="internal">
        <lane id=":j0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.47" width="3.00" shape="67.17,-41.67 63.52,-37.65 62.86,-36.91 62.19,-36.17 61.53,-35.43 60.88,-34.68 60.22,-33.93 59.57,-33.18 49.12,-20.97"/>
    </edge>
    <edge id=":j0_5" function="internal">
        <lane id=":j0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="5.78" width="3.50" shape="64.93,-43.67 63.65,-42.13 63.31,-41.74 62.96,-41.34 62.65,-41.01 62.24,-40.62 61.81,-40.24 61.37,-39.89 60.90,-39.56"/>
    </edge>
    <edge id=":j0_12" function="internal">
        <lane id=":j0_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="15.24" width="3.50" shape="60.90,-39.56 60.41,-39.25 59.91,-38.97 59.40,-38.71 58.87,-38.48 58.33,-38.28 57.78,-38.10 57.22,-37.96 56.65,-37.84 56.08,-37.75 55.50,-37.69 54.92,-37.66 54.34,-37.67 53.76,-37.70 53.18,-37.76 52.60,-37.85 52.03,-37.97 51.46,-38.12 50.90,-38.30 50.35,-38.51 49.81,-38.75 49.28,-39.01 48.77,-39.30 48.27,-39.62 47.79,-39.97 47.34,-40.32 46.80,-40.73"/>
    </edge>
    <edge id=":j0_6" function="internal">
        <lane id=":j0_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.44" length="16.14" width="3.00" shape="49.20,-43.27 49.61,-42.87 49.93,-42.58 50.24,-42.31 50.57,-42.07 50.91,-41.84 51.26,-41.63 51.62,-41.44 51.99,-41.27 52.37,-41.12 52.76,-40.99 53.16,-40.88 53.56,-40.79 53.97,-40.73 54.38,-40.69 54.79,-40.66 55.20,-40.67 55.61,-40.69 56.03,-40.73 56.44,-40.80 56.84,-40.89 57.24,-41.00 57.64,-41.14 58.02,-41.29 58.40,-41.47 58.77,-41.66 59.13,-41.88 59.48,-42.11 59.81,-42.37 60.14,-42.65 60.31,-42.80 60.63,-43.13 60.95,-43.47 62.88,-45.50"/>
    </edge>
    <edge id=":j0_7" function="internal">
        <lane id=":j0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.54" width="3.50" shape="49.20,-43.27 50.29,-42.24 50.66,-41.88 51.03,-41.52 51.40,-41.16 51.76,-40.80 52.12,-40.43 52.48,-40.06 52.83,-39.69 53.18,-39.31 53.53,-38.93 53.88,-38.55 54.22,-38.17 54.56,-37.78 54.89,-37.39 55.22,-36.99 55.55,-36.60 55.88,-36.20 56.20,-35.80 56.51,-35.40 57.14,-34.61 66.81,-22.15"/>
    </edge>
    <edge id=":j0_8" function="internal">
        <lane id=":j0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.00" length="27.06" width="3.00" shape="49.20,-43.27 52.45,-40.15 52.83,-39.78 53.22,-39.38 53.60,-38.97 53.97,-38.52 54.33,-38.05 54.66,-37.54 54.97,-37.01 55.23,-36.47 55.47,-35.90 55.66,-35.33 55.82,-34.74 55.94,-34.15 56.03,-33.55 56.07,-32.94 56.08,-32.33 56.05,-31.73 55.97,-31.13 55.87,-30.53 55.72,-29.94 55.53,-29.37 55.31,-28.80 55.06,-28.25 54.77,-27.72 54.45,-27.21 54.09,-26.73 53.73,-26.28 53.38,-25.88 49.12,-20.97"/>
    </edge>
    <edge id=":j0_9" function="internal">
        <lane id=":j0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.01" length="17.95" width="3.50" shape="44.64,-24.97 46.00,-26.41 46.31,-26.77 46.60,-27.12 46.87,-27.46 47.11,-27.82 47.35,-28.19 47.56,-28.56 47.77,-28.95 47.95,-29.34 48.12,-29.74 48.27,-30.15 48.41,-30.58 48.55,-31.04 48.69,-31.51 48.83,-31.97 48.96,-32.43 49.07,-32.88 49.18,-33.32 49.26,-33.76 49.33,-34.19 49.38,-34.61 49.41,-35.05 49.42,-35.16 49.41,-35.60 49.39,-36.00 49.34,-36.40 49.26,-36.80 49.17,-37.19 49.05,-37.58 48.91,-37.96 48.75,-38.32 48.57,-38.68 48.37,-39.03 48.14,-39.37 47.90,-39.69 47.65,-40.00 47.37,-40.29 47.05,-40.60 46.80,-40.73"/>
    </edge>
    <edge id=":j0_10" function="internal">
        <lane id=":j0_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.46" width="3.00" shape="44.64,-24.97 49.01,-29.75 51.34,-32.36 62.88,-45.50"/>
    </edge>
    <edge id=":j0_11" function="internal">
        <lane id=":j0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.18" length="8.55" width="3.50" shape="46.88,-22.97 50.51,-27.13 50.88,-27.54 51.29,-27.96 51.76,-28.37 52.27,-28.75 52.81,-29.08"/>
    </edge>
    <edge id=":j0_13" function="internal">
        <lane id=":j0_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.18" length="17.31" width="3.50" shape="52.81,-29.08 53.37,-29.37 53.96,-29.60 54.57,-29.79 55.19,-29.92 55.81,-30.01 56.45,-30.03 57.08,-30.01 57.71,-29.93 58.34,-29.80 58.95,-29.62 59.54,-29.38 60.11,-29.10 60.65,-28.77 61.17,-28.39 61.64,-27.97 62.06,-27.55 62.43,-27.15 66.81,-22.15"/>
    </edge>

    <edge id="e0" from="j1" to="j0" priority="3" shape="28.01,0.40 48.00,-21.97">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="3.00" shape="24.65,-2.60 44.64,-24.97"/>
        <lane id="e0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="3.00" shape="26.89,-0.60 46.88,-22.97"/>
    </edge>
    <edge id="e0r" from="j0" to="j1" priority="3" shape="48.00,-21.97 28.01,0.40">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="3.00" shape="49.12,-20.97 29.13,1.40"/>
    </edge>
    <edge id="e1" from="j2" to="j0" priority="1" shape="29.85,-59.19 48.00,-42.00">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.00" width="3.50" shape="31.05,-60.46 49.20,-43.27"/>
    </edge>
    <edge id="e1r" from="j0" to="j2" priority="1" shape="48.00,-42.00 29.85,-59.19">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.00" width="3.50" shape="46.80,-40.73 28.65,-57.92"/>
    </edge>
    <edge id="e2" from="j3" to="j0" priority="3" shape="83.99,-66.87 64.00,-44.50">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="3.50" shape="87.16,-64.04 67.17,-41.67"/>
        <lane id="e2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="2.50" shape="84.92,-66.04 64.93,-43.67"/>
    </edge>
    <edge id="e2r" from="j0" to="j3" priority="3" shape="64.00,-44.50 83.99,-66.87">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.00" width="3.00" shape="62.88,-45.50 82.87,-67.87"/>
    </edge>
    <edge id="e3" from="j4" to="j0" priority="1" shape="82.00,-2.22 65.50,-21.00">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.00" width="3.50" shape="80.69,-1.06 64.19,-19.84"/>
    </edge>
    <edge id="e3r" from="j0" to="j4" priority="1" shape="65.50,-21.00 82.00,-2.22">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="25.00" width="3.50" shape="66.81,-22.16 83.31,-3.38"/>
    </edge>

    <junction id="j0" type="priority" x="55.85" y="-32.79" incLanes="e3_0 e2_0 e2_1 e1_0 e0_0 e0_1" intLanes=":j0_0_0 :j0_1_0 :j0_2_0 :j0_3_0 :j0_4_0 :j0_12_0 :j0_6_0 :j0_7_0 :j0_8_0 :j0_9_0 :j0_10_0 :j0_13_0" shape="62.87,-18.69 68.13,-23.31 66.07,-26.14 64.86,-28.99 64.49,-31.85 64.97,-34.72 66.30,-37.60 68.47,-40.50 61.76,-46.50 59.74,-44.53 57.77,-43.22 55.85,-42.57 53.98,-42.57 52.17,-43.23 50.41,-44.54 45.59,-39.46 47.04,-37.66 47.77,-35.68 47.78,-33.52 47.08,-31.19 45.66,-28.67 43.53,-25.97 50.24,-19.97 52.20,-21.74 54.22,-22.71 56.30,-22.90 58.43,-22.29 60.62,-20.89">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="011110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110011110" cont="1"/>
    </junction>
    <junction id="j1" type="dead_end" x="28.01" y="0.40" incLanes="e0r_0" intLanes="" shape="28.01,0.40 30.25,2.40 28.01,0.40"/>
    <junction id="j2" type="dead_end" x="29.85" y="-59.19" incLanes="e1r_0" intLanes="" shape="29.85,-59.19 27.44,-56.65 29.85,-59.19"/>
    <junction id="j3" type="dead_end" x="83.99" y="-66.87" incLanes="e2r_0" intLanes="" shape="83.99,-66.87 81.75,-68.87 83.99,-66.87"/>
    <junction id="j4" type="dead_end" x="82.00" y="-2.22" incLanes="e3r_0" intLanes="" shape="82.00,-2.22 84.63,-4.53 82.00,-2.22"/>

    <junction id=":j0_12_0" type="internal" x="60.90" y="-39.56" incLanes=":j0_5_0 e0_0" intLanes=":j0_1_0 :j0_2_0 :j0_7_0 :j0_8_0 :j0_9_0 :j0_10_0"/>
    <junction id=":j0_13_0" type="internal" x="52.81" y="-29.08" incLanes=":j0_11_0 e2_0" intLanes=":j0_1_0 :j0_2_0 :j0_3_0 :j0_4_0 :j0_7_0 :j0_8_0"/>

    <connection from="e0" to="e1r" fromLane="0" toLane="0" shape="44.64,-24.97 46.00,-26.41 46.31,-26.77 46.60,-27.12 46.87,-27.46 47.11,-27.82 47.35,-28.19 47.56,-28.56 47.77,-28.95 47.95,-29.34 48.12,-29.74 48.27,-30.15 48.41,-30.58 48.55,-31.04 48.69,-31.51 48.83,-31.97 48.96,-32.43 49.07,-32.88 49.18,-33.32 49.26,-33.76 49.33,-34.19 49.38,-34.61 49.41,-35.05 49.42,-35.16 49.41,-35.60 49.39,-36.00 49.34,-36.40 49.26,-36.80 49.17,-37.19 49.05,-37.58 48.91,-37.96 48.75,-38.32 48.57,-38.68 48.37,-39.03 48.14,-39.37 47.90,-39.69 47.65,-40.00 47.37,-40.29 47.05,-40.60 46.80,-40.73" via=":j0_9_0" dir="r" state="M"/>
    <connection from="e0" to="e2r" fromLane="0" toLane="0" shape="44.64,-24.97 49.01,-29.75 51.34,-32.36 62.88,-45.50" via=":j0_10_0" dir="s" state="M"/>
    <connection from="e0" to="e3r" fromLane="1" toLane="0" shape="46.88,-22.97 50.51,-27.13 50.88,-27.54 51.29,-27.96 51.76,-28.37 52.27,-28.75 52.81,-29.08 53.37,-29.37 53.96,-29.60 54.57,-29.79 55.19,-29.92 55.81,-30.01 56.45,-30.03 57.08,-30.01 57.71,-29.93 58.34,-29.80 58.95,-29.62 59.54,-29.38 60.11,-29.10 60.65,-28.77 61.17,-28.39 61.64,-27.97 62.06,-27.55 62.43,-27.15 66.81,-22.16" via=":j0_11_0" dir="l" state="m"/>
    <connection from="e1" to="e2r" fromLane="0" toLane="0" shape="49.20,-43.27 49.61,-42.87 49.93,-42.58 50.24,-42.31 50.57,-42.07 50.91,-41.84 51.26,-41.63 51.62,-41.44 51.99,-41.27 52.37,-41.12 52.76,-40.99 53.16,-40.88 53.56,-40.79 53.97,-40.73 54.38,-40.69 54.79,-40.66 55.20,-40.67 55.61,-40.69 56.03,-40.73 56.44,-40.80 56.84,-40.89 57.24,-41.00 57.64,-41.14 58.02,-41.29 58.40,-41.47 58.77,-41.66 59.13,-41.88 59.48,-42.11 59.81,-42.37 60.14,-42.65 60.31,-42.80 60.63,-43.13 60.95,-43.47 62.88,-45.50" via=":j0_6_0" dir="r" state="m"/>
    <connection from="e1" to="e3r" fromLane="0" toLane="0" shape="49.20,-43.27 50.29,-42.24 50.66,-41.88 51.03,-41.52 51.40,-41.16 51.76,-40.80 52.12,-40.43 52.48,-40.06 52.83,-39.69 53.18,-39.31 53.53,-38.93 53.88,-38.55 54.22,-38.17 54.56,-37.78 54.89,-37.39 55.22,-36.99 55.55,-36.60 55.88,-36.20 56.20,-35.80 56.51,-35.40 57.14,-34.61 66.81,-22.16" via=":j0_7_0" dir="s" state="m"/>
    <connection from="e1" to="e0r" fromLane="0" toLane="0" shape="49.20,-43.27 52.45,-40.15 52.83,-39.78 53.22,-39.38 53.60,-38.97 53.97,-38.52 54.33,-38.05 54.66,-37.54 54.97,-37.01 55.23,-36.47 55.47,-35.90 55.66,-35.33 55.82,-34.74 55.94,-34.15 56.03,-33.55 56.07,-32.94 56.08,-32.33 56.05,-31.73 55.97,-31.13 55.87,-30.53 55.72,-29.94 55.53,-29.37 55.31,-28.80 55.06,-28.25 54.77,-27.72 54.45,-27.21 54.09,-26.73 53.73,-26.28 53.38,-25.88 49.12,-20.97" via=":j0_8_0" dir="l" state="m"/>
    <connection from="e2" to="e3r" fromLane="0" toLane="0" shape="67.17,-41.67 63.54,-37.64 63.23,-37.29 62.94,-36.94 62.66,-36.59 62.41,-36.25 62.18,-35.91 61.98,-35.56 61.80,-35.20 61.64,-34.84 61.50,-34.46 61.38,-34.08 61.28,-33.69 61.21,-33.30 61.15,-32.90 61.12,-32.50 61.12,-32.10 61.14,-31.70 61.18,-31.30 61.24,-30.91 61.32,-30.52 61.43,-30.13 61.56,-29.75 61.71,-29.38 61.88,-29.02 62.08,-28.67 62.29,-28.32 62.54,-27.96 62.76,-27.67 66.81,-22.16" via=":j0_3_0" dir="r" state="M"/>
    <connection from="e2" to="e0r" fromLane="0" toLane="0" shape="67.17,-41.67 63.52,-37.65 62.86,-36.91 62.19,-36.17 61.53,-35.43 60.88,-34.68 60.22,-33.93 59.57,-33.18 49.12,-20.97" via=":j0_4_0" dir="s" state="M"/>
    <connection from="e2" to="e1r" fromLane="1" toLane="0" shape="64.93,-43.67 63.65,-42.13 63.31,-41.74 62.96,-41.34 62.65,-41.01 62.24,-40.62 61.81,-40.24 61.37,-39.89 60.90,-39.56 60.41,-39.25 59.91,-38.97 59.40,-38.71 58.87,-38.48 58.33,-38.28 57.78,-38.10 57.22,-37.96 56.65,-37.84 56.08,-37.75 55.50,-37.69 54.92,-37.66 54.34,-37.67 53.76,-37.70 53.18,-37.76 52.60,-37.85 52.03,-37.97 51.46,-38.12 50.90,-38.30 50.35,-38.51 49.81,-38.75 49.28,-39.01 48.77,-39.30 48.27,-39.62 47.79,-39.97 47.34,-40.32 46.80,-40.73" via=":j0_5_0" dir="l" state="m"/>
    <connection from="e3" to="e0r" fromLane="0" toLane="0" shape="64.19,-19.84 63.81,-20.28 63.51,-20.61 63.22,-20.91 62.91,-21.20 62.59,-21.48 62.25,-21.74 61.91,-21.98 61.55,-22.21 61.19,-22.43 60.81,-22.62 60.40,-22.81 59.97,-23.01 59.53,-23.19 59.12,-23.36 58.72,-23.51 58.32,-23.63 57.91,-23.73 57.50,-23.82 57.08,-23.89 56.66,-23.93 56.23,-23.96 55.81,-23.96 55.38,-23.95 54.96,-23.92 54.54,-23.86 54.12,-23.79 53.71,-23.70 53.29,-23.59 52.89,-23.45 52.49,-23.30 52.10,-23.13 51.71,-22.95 51.34,-22.74 50.98,-22.52 50.62,-22.28 50.28,-22.02 49.95,-21.75 49.63,-21.46 49.30,-21.13 49.12,-20.97" via=":j0_0_0" dir="r" state="m"/>
    <connection from="e3" to="e1r" fromLane="0" toLane="0" shape="64.19,-19.84 60.56,-23.98 60.22,-24.36 59.88,-24.75 59.55,-25.15 59.22,-25.54 58.90,-25.94 58.58,-26.34 58.26,-26.74 57.94,-27.14 57.63,-27.55 57.32,-27.96 57.01,-28.37 56.71,-28.78 56.40,-29.20 56.11,-29.61 55.50,-30.47 55.22,-30.87 54.93,-31.26 54.64,-31.66 54.35,-32.05 54.06,-32.44 53.76,-32.83 53.46,-33.22 53.16,-33.60 52.86,-33.98 52.55,-34.37 52.24,-34.74 51.93,-35.12 51.62,-35.50 51.30,-35.87 50.98,-36.24 50.66,-36.61 50.34,-36.97 50.01,-37.34 49.69,-37.70 49.36,-38.06 49.02,-38.42 48.69,-38.78 48.35,-39.13 48.01,-39.48 47.67,-39.83 47.32,-40.18 46.80,-40.73" via=":j0_1_0" dir="s" state="m"/>
    <connection from="e3" to="e2r" fromLane="0" toLane="0" shape="64.19,-19.84 59.83,-24.27 59.46,-24.66 59.09,-25.08 58.71,-25.54 58.36,-26.02 58.03,-26.52 57.72,-27.04 57.44,-27.57 57.18,-28.11 56.95,-28.66 56.74,-29.23 56.57,-29.80 56.42,-30.38 56.29,-30.97 56.20,-31.56 56.13,-32.16 56.09,-32.76 56.08,-33.36 56.10,-33.96 56.15,-34.56 56.22,-35.15 56.32,-35.74 56.45,-36.33 56.61,-36.91 56.80,-37.47 57.01,-38.03 57.25,-38.58 57.51,-39.12 57.80,-39.64 58.11,-40.14 58.44,-40.63 58.80,-41.11 59.18,-41.56 59.56,-41.97 59.92,-42.36 62.88,-45.50" via=":j0_2_0" dir="l" state="m"/>

    <connection from=":j0_0" to="e0r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_1" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_2" to="e2r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_3" to="e3r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_4" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_5" to="e1r" fromLane="0" toLane="0" via=":j0_12_0" dir="l" state="m"/>
    <connection from=":j0_12" to="e1r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_6" to="e2r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_7" to="e3r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_8" to="e0r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j0_9" to="e1r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_10" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_11" to="e3r" fromLane="0" toLane="0" via=":j0_13_0" dir="l" state="m"/>
    <connection from=":j0_13" to="e3r" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
