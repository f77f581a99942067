<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:19.253432+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/frankenburg/frankenburg.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/frankenburg/frankenburg.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/frankenburg/frankenburg.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.frankenburg.net.xml.4rxi80by.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="5.16,-66.50,103.82,6.20" origBoundary="5.16,-66.50,103.82,6.20" projParameter="!"/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.20" length="12.39" width="3.00" shape="57.25,-27.22 56.75,-27.23 56.25,-27.24 55.77,-27.24 55.30,-27.23 54.84,-27.21 54.40,-27.18 53.97,-27.13 53.55,-27.07 53.15,-26.99 52.78,-26.89 52.42,-26.77 52.09,-26.64 51.79,-26.49 51.51,-26.32 51.25,-26.14 51.02,-25.95 50.81,-25.74 50.61,-25.51 50.44,-25.28 50.29,-25.03 50.16,-24.78 50.05,-24.53 49.94,-24.23 49.86,-23.81 49.79,-23.46 49.71,-23.03 49.65,-22.74 47.50,-21.89"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.96" width="3.00" shape="57.25,-27.22 45.83,-28.69 44.84,-28.88 44.33,-28.99 43.78,-29.11 43.28,-29.22 42.79,-29.35 42.29,-29.48 41.79,-29.61 41.30,-29.75 40.81,-29.89 38.62,-30.55"/>
    </edge>
    <edge id=":j0_2" function="internal">
        <lane id=":j0_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.22" length="19.50" width="3.00" shape="57.25,-27.22 51.10,-28.05 50.53,-28.12 49.89,-28.23 49.22,-28.43 48.56,-28.71 47.92,-29.07 47.33,-29.50 46.79,-29.99 46.30,-30.55 45.87,-31.17 45.52,-31.84 45.24,-32.55 45.04,-33.30 44.92,-34.08 44.88,-34.75 44.90,-35.01 46.34,-37.59"/>
    </edge>
    <edge id=":j0_3" function="internal">
        <lane id=":j0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.75" length="17.95" width="3.00" shape="49.32,-37.16 47.36,-34.71 47.32,-34.11 47.35,-33.61 47.44,-33.12 47.59,-32.64 47.79,-32.18 48.04,-31.75 48.35,-31.35 48.69,-30.99 49.08,-30.68 49.50,-30.41 49.95,-30.19 50.42,-30.02 50.91,-29.91 51.20,-29.85 57.47,-28.67 57.75,-30.18"/>
    </edge>
    <edge id=":j0_4" function="internal">
        <lane id=":j0_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.31" width="3.00" shape="49.32,-37.16 47.36,-34.71 47.29,-34.11 47.24,-33.61 47.19,-33.12 47.15,-32.62 47.11,-32.12 47.08,-31.62 47.06,-31.12 47.04,-30.62 47.03,-30.12 47.02,-29.62 47.02,-29.02 47.01,-28.52 47.00,-28.02 46.99,-27.52 46.97,-27.02 46.93,-26.52 46.89,-26.02 46.83,-25.53 46.76,-25.03 46.71,-24.76 46.61,-24.27 46.49,-23.78 46.45,-23.64 47.50,-21.89"/>
    </edge>
    <edge id=":j0_5" function="internal">
        <lane id=":j0_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.53" length="12.84" width="3.00" shape="49.32,-37.16 47.36,-34.71 47.25,-34.21 47.04,-33.75 46.69,-33.27 46.32,-32.93 45.91,-32.65 45.46,-32.43 45.00,-32.25 44.51,-32.12 44.03,-32.01 43.53,-31.92 43.24,-31.86 42.75,-31.78 42.25,-31.72 41.67,-31.67 41.17,-31.66 40.67,-31.68 40.18,-31.73 39.68,-31.81 39.19,-31.92 38.99,-31.97"/>
    </edge>
    <edge id=":j0_6" function="internal">
        <lane id=":j0_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.73" length="10.05" width="3.00" shape="39.38,-33.45 39.86,-33.33 40.32,-33.21 40.78,-33.10 41.22,-33.01 41.66,-32.94 42.08,-32.89 42.50,-32.87 42.90,-32.87 43.28,-32.91 43.65,-32.98 43.99,-33.07 44.31,-33.20 44.59,-33.36 44.84,-33.55 45.04,-33.75 45.21,-34.01 45.34,-34.30 45.38,-34.54 45.40,-34.83 45.38,-35.00 46.34,-37.59"/>
    </edge>
    <edge id=":j0_7" function="internal">
        <lane id=":j0_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.67" width="3.00" shape="39.38,-33.45 40.05,-33.28 40.52,-33.16 40.99,-33.04 41.47,-32.93 41.94,-32.83 42.42,-32.73 42.90,-32.63 43.38,-32.53 43.86,-32.44 44.34,-32.36 44.82,-32.27 45.30,-32.19 57.75,-30.18"/>
    </edge>
    <edge id=":j0_8" function="internal">
        <lane id=":j0_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.80" length="18.79" width="3.00" shape="39.38,-33.45 40.84,-33.09 41.35,-32.97 41.87,-32.85 42.40,-32.71 42.94,-32.55 43.49,-32.37 44.04,-32.16 44.60,-31.92 45.16,-31.63 45.68,-31.32 45.97,-31.11 46.47,-30.74 46.97,-30.29 47.44,-29.79 47.88,-29.25 48.27,-28.67 48.62,-28.06 48.92,-27.41 49.17,-26.73 49.37,-26.02 49.51,-25.29 49.59,-24.54 49.61,-23.78 49.59,-23.11 49.56,-22.80 47.50,-21.89"/>
    </edge>
    <edge id=":j0_9" function="internal">
        <lane id=":j0_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.91" length="15.07" width="3.00" shape="44.61,-22.74 46.51,-23.74 46.66,-24.32 46.73,-24.82 46.76,-25.31 46.75,-25.81 46.70,-26.31 46.60,-26.80 46.46,-27.28 46.28,-27.75 46.06,-28.20 45.80,-28.62 45.51,-29.03 45.18,-29.41 44.82,-29.76 44.44,-30.07 44.03,-30.36 43.60,-30.62 43.16,-30.86 42.71,-31.07 42.24,-31.25 41.77,-31.42 41.29,-31.57 40.81,-31.70 40.33,-31.83 39.84,-31.94 39.35,-32.05 39.03,-32.12"/>
    </edge>
    <edge id=":j0_10" function="internal">
        <lane id=":j0_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.23" width="3.00" shape="44.61,-22.74 46.51,-23.74 46.67,-24.32 46.79,-24.80 46.89,-25.29 46.97,-25.79 47.04,-26.28 47.09,-26.78 47.12,-27.28 47.14,-27.78 47.14,-28.28 47.12,-28.78 47.09,-29.38 47.07,-29.88 47.05,-30.38 47.04,-30.88 47.04,-31.48 47.06,-31.98 47.08,-32.47 47.12,-32.97 47.17,-33.47 47.22,-33.97 47.24,-34.12 47.32,-34.61 46.34,-37.59"/>
    </edge>
    <edge id=":j0_11" function="internal">
        <lane id=":j0_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.06" length="15.79" width="3.00" shape="44.61,-22.74 46.51,-23.74 46.65,-24.22 46.81,-24.69 46.97,-25.17 47.17,-25.63 47.39,-26.07 47.60,-26.41 47.90,-26.82 48.23,-27.19 48.60,-27.52 49.00,-27.82 49.43,-28.09 49.87,-28.32 50.33,-28.51 50.80,-28.67 51.29,-28.80 51.78,-28.90 52.27,-28.97 52.77,-29.02 53.27,-29.04 53.77,-29.05 54.27,-29.03 54.77,-29.00 55.27,-28.95 55.76,-28.90 56.26,-28.84 56.75,-28.77 57.49,-28.66"/>
    </edge>

    <edge id="e0" from="j1" to="j0" priority="1" shape="5.16,-40.94 39.00,-32.00">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" width="3.00" shape="5.54,-42.39 39.38,-33.45"/>
    </edge>
    <edge id="e0r" from="j0" to="j1" priority="1" shape="39.00,-32.00 5.16,-40.94">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.00" width="3.00" shape="38.62,-30.55 4.78,-39.49"/>
    </edge>
    <edge id="e1" from="j0" to="j2" priority="1" shape="47.37,-34.81 47.44,-35.30 47.52,-35.80 47.60,-36.29 47.70,-36.78 47.81,-37.27 47.92,-37.75 48.05,-38.24 48.18,-38.72 48.32,-39.20 48.48,-39.67 48.64,-40.15 48.81,-40.62 48.99,-41.08 49.22,-41.64 59.75,-66.50">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.88" width="3.00" shape="46.34,-37.59 46.46,-38.11 46.60,-38.63 46.74,-39.13 46.89,-39.65 47.06,-40.15 47.22,-40.64 47.41,-41.15 47.60,-41.64 47.84,-42.22 58.37,-67.09"/>
    </edge>
    <edge id="e1r" from="j2" to="j0" priority="1" shape="59.75,-66.50 49.22,-41.64 48.99,-41.08 48.81,-40.62 48.64,-40.15 48.48,-39.67 48.32,-39.20 48.18,-38.72 48.05,-38.24 47.92,-37.75 47.81,-37.27 47.70,-36.78 47.60,-36.29 47.52,-35.80 47.44,-35.30 47.37,-34.81">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.10" width="3.00" shape="61.13,-65.91 50.60,-41.06 50.38,-40.52 50.21,-40.09 50.06,-39.66 49.90,-39.19 49.75,-38.75 49.62,-38.31 49.50,-37.85 49.38,-37.39 49.32,-37.16"/>
    </edge>
    <edge id="e2" from="j3" to="j0" priority="1" shape="103.82,-20.75 57.50,-28.70">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.00" width="4.60" shape="103.43,-18.48 57.11,-26.43"/>
    </edge>
    <edge id="e2r" from="j0" to="j3" priority="1" shape="57.50,-28.70 103.82,-20.75">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.00" width="3.00" shape="57.75,-30.18 104.07,-22.23"/>
    </edge>
    <edge id="e3" from="j0" to="j4" priority="1" shape="46.51,-23.74 46.37,-23.26 46.22,-22.78 46.06,-22.31 45.88,-21.84 45.70,-21.38 45.51,-20.91 45.30,-20.46 45.08,-20.01 44.85,-19.57 44.61,-19.13 44.36,-18.69 44.10,-18.27 43.83,-17.85 43.54,-17.44 43.25,-17.03 42.95,-16.63 42.63,-16.24 42.31,-15.86 41.98,-15.49 41.64,-15.12 41.29,-14.77 40.86,-14.35 19.00,6.20">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.40" width="3.00" shape="47.50,-21.89 47.28,-21.30 47.09,-20.83 46.89,-20.31 46.65,-19.81 46.42,-19.33 46.17,-18.86 45.92,-18.40 45.65,-17.92 45.37,-17.47 45.07,-17.01 44.76,-16.57 44.46,-16.15 44.13,-15.70 43.78,-15.28 43.44,-14.88 43.09,-14.48 42.72,-14.08 42.34,-13.70 41.90,-13.27 20.03,7.29"/>
    </edge>
    <edge id="e3r" from="j4" to="j0" priority="1" shape="19.00,6.20 40.86,-14.35 41.29,-14.77 41.64,-15.12 41.98,-15.49 42.31,-15.86 42.63,-16.24 42.95,-16.63 43.25,-17.03 43.54,-17.44 43.83,-17.85 44.10,-18.27 44.36,-18.69 44.61,-19.13 44.85,-19.57 45.08,-20.01 45.30,-20.46 45.51,-20.91 45.70,-21.38 45.88,-21.84 46.06,-22.31 46.22,-22.78 46.37,-23.26 46.51,-23.74">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="38.81" width="3.00" shape="17.97,5.11 39.83,-15.44 40.24,-15.84 40.56,-16.16 40.87,-16.50 41.18,-16.84 41.48,-17.20 41.77,-17.56 42.04,-17.91 42.32,-18.31 42.59,-18.69 42.83,-19.07 43.07,-19.46 43.30,-19.86 43.53,-20.28 43.74,-20.69 43.95,-21.11 44.13,-21.51 44.31,-21.93 44.48,-22.38 44.62,-22.74"/>
    </edge>

    <junction id="j0" type="right_before_left" x="48.23" y="-29.17" incLanes="e2_0 e1r_0 e0_0 e3r_0" intLanes=":j0_0_0 :j0_1_0 :j0_2_0 :j0_3_0 :j0_4_0 :j0_5_0 :j0_6_0 :j0_7_0 :j0_8_0 :j0_9_0 :j0_10_0 :j0_11_0" shape="56.72,-24.17 58.01,-31.66 55.52,-32.20 53.55,-32.88 52.10,-33.71 51.16,-34.67 50.74,-35.78 50.81,-36.95 44.85,-37.80 43.89,-35.70 43.13,-35.07 42.19,-34.73 41.07,-34.67 39.77,-34.90 38.23,-29.10 40.19,-28.45 41.70,-27.67 42.75,-26.75 43.34,-25.69 43.48,-24.49 43.17,-23.16 48.94,-21.47 50.38,-23.46 51.54,-24.05 52.98,-24.36 54.71,-24.40">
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
    <junction id="j1" type="dead_end" x="5.16" y="-40.94" incLanes="e0r_0" intLanes="" shape="5.16,-40.94 4.39,-38.04 5.16,-40.94"/>
    <junction id="j2" type="dead_end" x="59.75" y="-66.50" incLanes="e1_0" intLanes="" shape="59.75,-66.50 56.99,-67.67 59.75,-66.50"/>
    <junction id="j3" type="dead_end" x="103.82" y="-20.75" incLanes="e2r_0" intLanes="" shape="103.82,-20.75 104.33,-23.71 103.82,-20.75"/>
    <junction id="j4" type="dead_end" x="19.00" y="6.20" incLanes="e3_0" intLanes="" shape="19.00,6.20 21.05,8.39 19.00,6.20"/>

    <connection from="e0" to="e1" fromLane="0" toLane="0" shape="39.38,-33.45 39.86,-33.33 40.32,-33.21 40.78,-33.10 41.22,-33.01 41.66,-32.94 42.08,-32.89 42.50,-32.87 42.90,-32.87 43.28,-32.91 43.65,-32.98 43.99,-33.07 44.31,-33.20 44.59,-33.36 44.84,-33.55 45.04,-33.75 45.21,-34.01 45.34,-34.30 45.38,-34.54 45.40,-34.83 45.38,-35.00 46.34,-37.59" via=":j0_6_0" dir="r" state="M"/>
    <connection from="e0" to="e2r" fromLane="0" toLane="0" shape="39.38,-33.45 40.05,-33.28 40.52,-33.16 40.99,-33.04 41.47,-32.93 41.94,-32.83 42.42,-32.73 42.90,-32.63 43.38,-32.53 43.86,-32.44 44.34,-32.36 44.82,-32.27 45.30,-32.19 57.75,-30.18" via=":j0_7_0" dir="s" state="="/>
    <connection from="e0" to="e3" fromLane="0" toLane="0" shape="39.38,-33.45 40.84,-33.09 41.35,-32.97 41.87,-32.85 42.40,-32.71 42.94,-32.55 43.49,-32.37 44.04,-32.16 44.60,-31.92 45.16,-31.63 45.68,-31.32 45.97,-31.11 46.47,-30.74 46.97,-30.29 47.44,-29.79 47.88,-29.25 48.27,-28.67 48.62,-28.06 48.92,-27.41 49.17,-26.73 49.37,-26.02 49.51,-25.29 49.59,-24.54 49.61,-23.78 49.59,-23.11 49.56,-22.80 47.50,-21.89" via=":j0_8_0" dir="l" state="="/>
    <connection from="e1r" to="e2r" fromLane="0" toLane="0" shape="49.32,-37.16 47.36,-34.71 47.32,-34.11 47.35,-33.61 47.44,-33.12 47.59,-32.64 47.79,-32.18 48.04,-31.75 48.35,-31.35 48.69,-30.99 49.08,-30.68 49.50,-30.41 49.95,-30.19 50.42,-30.02 50.91,-29.91 51.20,-29.85 57.47,-28.67 57.75,-30.18" via=":j0_3_0" dir="r" state="M"/>
    <connection from="e1r" to="e3" fromLane="0" toLane="0" shape="49.32,-37.16 47.36,-34.71 47.29,-34.11 47.24,-33.61 47.19,-33.12 47.15,-32.62 47.11,-32.12 47.08,-31.62 47.06,-31.12 47.04,-30.62 47.03,-30.12 47.02,-29.62 47.02,-29.02 47.01,-28.52 47.00,-28.02 46.99,-27.52 46.97,-27.02 46.93,-26.52 46.89,-26.02 46.83,-25.53 46.76,-25.03 46.71,-24.76 46.61,-24.27 46.49,-23.78 46.45,-23.64 47.50,-21.89" via=":j0_4_0" dir="s" state="="/>
    <connection from="e1r" to="e0r" fromLane="0" toLane="0" shape="49.32,-37.16 47.36,-34.71 47.25,-34.21 47.04,-33.75 46.69,-33.27 46.32,-32.93 45.91,-32.65 45.46,-32.43 45.00,-32.25 44.51,-32.12 44.03,-32.01 43.53,-31.92 43.24,-31.86 42.75,-31.78 42.25,-31.72 41.67,-31.67 41.17,-31.66 40.67,-31.68 40.18,-31.73 39.68,-31.81 39.19,-31.92 38.99,-31.97 38.62,-30.55" via=":j0_5_0" dir="l" state="="/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" shape="57.11,-26.43 57.25,-27.22 56.75,-27.23 56.25,-27.24 55.77,-27.24 55.30,-27.23 54.84,-27.21 54.40,-27.18 53.97,-27.13 53.55,-27.07 53.15,-26.99 52.78,-26.89 52.42,-26.77 52.09,-26.64 51.79,-26.49 51.51,-26.32 51.25,-26.14 51.02,-25.95 50.81,-25.74 50.61,-25.51 50.44,-25.28 50.29,-25.03 50.16,-24.78 50.05,-24.53 49.94,-24.23 49.94,-24.15 49.86,-23.81 49.79,-23.46 49.71,-23.03 49.65,-22.74 47.50,-21.89" via=":j0_0_0" dir="r" state="M"/>
    <connection from="e2" to="e0r" fromLane="0" toLane="0" shape="57.11,-26.43 57.25,-27.22 45.83,-28.69 44.84,-28.88 44.33,-28.99 43.78,-29.11 43.28,-29.22 42.79,-29.35 42.29,-29.48 41.79,-29.61 41.30,-29.75 40.81,-29.89 38.62,-30.55" via=":j0_1_0" dir="s" state="="/>
    <connection from="e2" to="e1" fromLane="0" toLane="0" shape="57.11,-26.43 57.25,-27.22 51.10,-28.05 50.53,-28.12 49.89,-28.23 49.22,-28.43 48.56,-28.71 47.92,-29.07 47.33,-29.50 46.79,-29.99 46.30,-30.55 45.87,-31.17 45.52,-31.84 45.24,-32.55 45.04,-33.30 44.92,-34.08 44.88,-34.75 44.90,-35.01 46.34,-37.59" via=":j0_2_0" dir="l" state="="/>
    <connection from="e3r" to="e0r" fromLane="0" toLane="0" shape="44.62,-22.74 46.51,-23.74 46.66,-24.32 46.73,-24.82 46.76,-25.31 46.75,-25.81 46.70,-26.31 46.60,-26.80 46.46,-27.28 46.28,-27.75 46.06,-28.20 45.80,-28.62 45.51,-29.03 45.18,-29.41 44.82,-29.76 44.44,-30.07 44.03,-30.36 43.60,-30.62 43.16,-30.86 42.71,-31.07 42.24,-31.25 41.77,-31.42 41.29,-31.57 40.81,-31.70 40.33,-31.83 39.84,-31.94 39.35,-32.05 38.94,-32.14 38.62,-30.55" via=":j0_9_0" dir="r" state="M"/>
    <connection from="e3r" to="e1" fromLane="0" toLane="0" shape="44.62,-22.74 46.51,-23.74 46.67,-24.32 46.79,-24.80 46.89,-25.29 46.97,-25.79 47.04,-26.28 47.09,-26.78 47.12,-27.28 47.14,-27.78 47.14,-28.28 47.12,-28.78 47.09,-29.38 47.07,-29.88 47.05,-30.38 47.04,-30.88 47.04,-31.48 47.06,-31.98 47.08,-32.47 47.12,-32.97 47.17,-33.47 47.22,-33.97 47.24,-34.12 47.32,-34.61 46.34,-37.59" via=":j0_10_0" dir="s" state="="/>
    <connection from="e3r" to="e2r" fromLane="0" toLane="0" shape="44.62,-22.74 46.51,-23.74 46.65,-24.22 46.81,-24.69 46.97,-25.17 47.17,-25.63 47.39,-26.07 47.60,-26.41 47.90,-26.82 48.23,-27.19 48.60,-27.52 49.00,-27.82 49.43,-28.09 49.87,-28.32 50.33,-28.51 50.80,-28.67 51.29,-28.80 51.78,-28.90 52.27,-28.97 52.77,-29.02 53.27,-29.04 53.77,-29.05 54.27,-29.03 54.77,-29.00 55.27,-28.95 55.76,-28.90 56.26,-28.84 56.75,-28.77 57.50,-28.66 57.75,-30.18" via=":j0_11_0" dir="l" state="="/>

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
