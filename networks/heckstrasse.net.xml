<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:38:43.415308+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/heckstrasse/heckstrasse.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/heckstrasse/heckstrasse.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/heckstrasse/heckstrasse.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.heckstrasse.net.xml.vlda8xqf.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-6.06,-75.37,105.03,10.72" origBoundary="-6.06,-72.96,105.03,10.72" projParameter="!"/>

    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.83" width="4.00" shape="59.23,-15.72 50.99,-18.24 44.23,-19.39 38.97,-19.18 35.20,-17.60"/>
    </edge>
    <edge id=":j3_1" function="internal">
        <lane id=":j3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.02" length="40.40" width="4.00" shape="59.23,-15.72 50.77,-21.61 49.21,-29.63 53.37,-38.52 62.00,-47.00"/>
    </edge>
    <edge id=":j3_2" function="internal">
        <lane id=":j3_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.31" length="27.96" width="3.30" shape="66.20,-41.40 64.18,-39.92 63.79,-39.63 63.40,-39.34 63.01,-39.05 62.64,-38.76 62.27,-38.46 61.90,-38.17 61.55,-37.87 61.21,-37.57 60.88,-37.26 60.56,-36.95 60.25,-36.63 59.96,-36.30 59.67,-35.96 59.39,-35.62 59.13,-35.27 58.88,-34.91 58.64,-34.54 58.41,-34.16 58.19,-33.78 57.98,-33.39 57.79,-32.99 57.60,-32.59 57.44,-32.18 57.28,-31.77 57.14,-31.35 57.01,-30.93 56.89,-30.50 56.78,-30.07 56.69,-29.63 56.62,-29.20 56.55,-28.76 56.51,-28.32 56.47,-27.88 56.45,-27.43 56.44,-26.99 56.45,-26.55 56.47,-26.10 56.50,-25.66 56.55,-25.22 56.61,-24.78 56.69,-24.34 56.77,-23.90 56.88,-23.46 57.02,-22.91 57.15,-22.46 57.27,-22.03 57.41,-21.63 57.56,-21.26 57.74,-20.88 57.98,-20.48 58.19,-20.19 58.43,-19.92 58.69,-19.67 58.97,-19.45 59.27,-19.24 59.58,-19.06 59.92,-18.90 60.30,-18.73"/>
    </edge>
    <edge id=":j3_3" function="internal">
        <lane id=":j3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.09" width="4.00" shape="66.20,-41.40 63.00,-39.00 61.40,-37.80 59.41,-36.30 57.42,-34.79 55.43,-33.28 53.85,-32.07 52.26,-30.86 50.68,-29.64 48.70,-28.11 47.52,-27.20 46.34,-26.28 44.77,-25.05 43.59,-24.12 42.02,-22.89 40.45,-21.65 38.89,-20.41 37.33,-19.17 35.20,-17.60"/>
    </edge>
    <edge id=":j3_4" function="internal">
        <lane id=":j3_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.08" width="4.00" shape="31.01,-23.21 33.05,-24.65 35.45,-26.45 37.04,-27.65 38.63,-28.86 40.22,-30.06 41.81,-31.27 43.79,-32.79 45.77,-34.31 47.35,-35.53 48.54,-36.45 50.12,-37.67 52.48,-39.51 54.05,-40.74 56.02,-42.28 57.59,-43.52 59.54,-45.06 62.00,-47.00"/>
    </edge>
    <edge id=":j3_5" function="internal">
        <lane id=":j3_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.57" width="3.30" shape="33.10,-20.40 33.65,-20.81 34.09,-21.13 34.55,-21.43 35.03,-21.73 35.51,-22.00 36.01,-22.25 36.51,-22.49 37.03,-22.70"/>
    </edge>
    <edge id=":j3_6" function="internal">
        <lane id=":j3_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="24.17" width="3.30" shape="37.03,-22.70 37.55,-22.90 38.07,-23.08 38.61,-23.24 39.15,-23.37 39.69,-23.49 40.24,-23.59 40.79,-23.66 41.34,-23.72 41.90,-23.75 42.46,-23.77 43.01,-23.76 43.57,-23.73 44.13,-23.68 44.68,-23.61 45.23,-23.52 45.77,-23.41 46.21,-23.31 46.74,-23.17 47.25,-23.01 47.75,-22.85 60.30,-18.73"/>
    </edge>

    <edge id="e0" from="j0" to="j3" priority="1" shape="73.88,-12.15 59.75,-17.18 59.18,-17.38 58.24,-17.71 57.30,-18.04 56.82,-18.20 55.87,-18.52 54.93,-18.83 53.97,-19.14 53.02,-19.45 52.12,-19.73 51.11,-20.04 50.16,-20.33 49.20,-20.62 48.24,-20.90 47.28,-21.18 46.32,-21.45 44.39,-22.00">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.10" shape="73.36,-10.69 59.23,-15.72"/>
    </edge>
    <edge id="e0r" from="j3" to="j0" priority="1" shape="59.75,-17.18 73.88,-12.15">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.00" width="3.30" shape="60.30,-18.73 74.43,-13.70"/>
    </edge>
    <edge id="e1" from="j1" to="j3" priority="3" shape="-6.06,10.72 34.00,-19.20">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="-9.05,6.71 31.01,-23.21"/>
        <lane id="e1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="3.00" shape="-6.96,9.52 33.10,-20.40"/>
    </edge>
    <edge id="e1r" from="j3" to="j1" priority="3" shape="34.00,-19.20 -6.06,10.72">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="35.20,-17.60 -4.86,12.32"/>
    </edge>
    <edge id="e2" from="j2" to="j3" priority="3" shape="105.03,-72.96 65.00,-43.00">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.00" width="4.00" shape="106.23,-71.36 66.20,-41.40"/>
    </edge>
    <edge id="e2r" from="j3" to="j2" priority="3" shape="63.20,-45.40 103.23,-75.37">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.01" width="4.00" shape="62.00,-47.00 102.03,-76.97"/>
    </edge>

    <junction id="j0" type="dead_end" x="73.88" y="-12.15" incLanes="e0r_0" intLanes="" shape="73.88,-12.15 74.99,-15.26 73.88,-12.15"/>
    <junction id="j1" type="dead_end" x="-6.06" y="10.72" incLanes="e1r_0" intLanes="" shape="-6.06,10.72 -3.67,13.92 -6.06,10.72"/>
    <junction id="j2" type="dead_end" x="105.03" y="-72.96" incLanes="e2r_0" intLanes="" shape="105.03,-72.96 100.83,-78.57 103.23,-75.37"/>
    <junction id="j3" type="priority" x="54.19" y="-24.25" incLanes="e0_0 e2_0 e1_0 e1_1" intLanes=":j3_0_0 :j3_1_0 :j3_2_0 :j3_3_0 :j3_4_0 :j3_6_0" shape="58.71,-14.26 60.86,-20.29 56.97,-22.59 55.73,-25.53 56.66,-28.91 59.24,-32.55 62.99,-36.24 67.40,-39.80 60.80,-48.60 29.81,-24.81 36.39,-16.00 38.58,-17.11 41.38,-17.67 44.79,-17.66 48.81,-17.09 53.46,-15.96">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":j3_6_0" type="internal" x="37.03" y="-22.70" incLanes=":j3_5_0 e2_0" intLanes=":j3_1_0 :j3_2_0 :j3_3_0"/>

    <connection from="e0" to="e1r" fromLane="0" toLane="0" via=":j3_0_0" dir="r" state="m"/>
    <connection from="e0" to="e2r" fromLane="0" toLane="0" via=":j3_1_0" dir="l" state="m"/>
    <connection from="e1" to="e2r" fromLane="0" toLane="0" shape="31.01,-23.21 33.05,-24.65 35.45,-26.45 37.04,-27.65 38.63,-28.86 40.22,-30.06 41.81,-31.27 43.79,-32.79 45.77,-34.31 47.35,-35.53 48.54,-36.45 50.12,-37.67 52.48,-39.51 54.05,-40.74 56.02,-42.28 57.59,-43.52 59.54,-45.06 62.00,-47.00" via=":j3_4_0" dir="s" state="M"/>
    <connection from="e1" to="e0r" fromLane="1" toLane="0" shape="33.10,-20.40 33.65,-20.81 34.09,-21.13 34.55,-21.43 35.03,-21.73 35.51,-22.00 36.01,-22.25 36.51,-22.49 37.03,-22.70 37.55,-22.90 38.07,-23.08 38.61,-23.24 39.15,-23.37 39.69,-23.49 40.24,-23.59 40.79,-23.66 41.34,-23.72 41.90,-23.75 42.46,-23.77 43.01,-23.76 43.57,-23.73 44.13,-23.68 44.68,-23.61 45.23,-23.52 45.77,-23.41 46.21,-23.31 46.74,-23.17 47.25,-23.01 47.75,-22.85 60.30,-18.73" via=":j3_5_0" dir="l" state="m"/>
    <connection from="e2" to="e0r" fromLane="0" toLane="0" shape="66.20,-41.40 64.18,-39.92 63.79,-39.63 63.40,-39.34 63.01,-39.05 62.64,-38.76 62.27,-38.46 61.90,-38.17 61.55,-37.87 61.21,-37.57 60.88,-37.26 60.56,-36.95 60.25,-36.63 59.96,-36.30 59.67,-35.96 59.39,-35.62 59.13,-35.27 58.88,-34.91 58.64,-34.54 58.41,-34.16 58.19,-33.78 57.98,-33.39 57.79,-32.99 57.60,-32.59 57.44,-32.18 57.28,-31.77 57.14,-31.35 57.01,-30.93 56.89,-30.50 56.78,-30.07 56.69,-29.63 56.62,-29.20 56.55,-28.76 56.51,-28.32 56.47,-27.88 56.45,-27.43 56.44,-26.99 56.45,-26.55 56.47,-26.10 56.50,-25.66 56.55,-25.22 56.61,-24.78 56.69,-24.34 56.77,-23.90 56.88,-23.46 57.02,-22.91 57.15,-22.46 57.27,-22.03 57.41,-21.63 57.56,-21.26 57.74,-20.88 57.77,-20.83 57.98,-20.48 58.19,-20.19 58.43,-19.92 58.69,-19.67 58.97,-19.45 59.27,-19.24 59.58,-19.06 59.92,-18.90 60.30,-18.73" via=":j3_2_0" dir="r" state="M"/>
    <connection from="e2" to="e1r" fromLane="0" toLane="0" shape="66.20,-41.40 63.00,-39.00 61.40,-37.80 59.41,-36.30 57.42,-34.79 55.43,-33.28 53.85,-32.07 52.26,-30.86 50.68,-29.64 48.70,-28.11 47.52,-27.20 46.34,-26.28 44.77,-25.05 43.59,-24.12 42.02,-22.89 40.45,-21.65 38.89,-20.41 37.33,-19.17 35.20,-17.60" via=":j3_3_0" dir="s" state="M"/>

    <connection from=":j3_0" to="e1r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j3_1" to="e2r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j3_2" to="e0r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j3_3" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_4" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_5" to="e0r" fromLane="0" toLane="0" via=":j3_6_0" dir="l" state="m"/>
    <connection from=":j3_6" to="e0r" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
