<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T17:14:24.973766+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="neuweiler.nod.xml"/>
        <edge-files value="neuweiler.edg.xml"/>
        <connection-files value="neuweiler.con.xml"/>
    </input>

    <output>
        <output-file value="neuweiler.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="11.50,-92.43,148.66,1.90" origBoundary="11.50,-92.43,148.66,1.90" projParameter="!"/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.04" length="15.40" width="4.60" shape="66.79,-29.77 65.95,-30.50 65.12,-31.18 64.31,-31.81 63.51,-32.40 62.72,-32.94 61.95,-33.43 61.19,-33.87 60.44,-34.26 59.71,-34.61 58.98,-34.90 58.28,-35.15 57.58,-35.36 56.90,-35.51 56.24,-35.62 55.58,-35.67 54.94,-35.69 54.31,-35.65 53.70,-35.56 53.10,-35.43"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.34" length="23.91" width="4.65" shape="66.79,-29.77 65.66,-30.82 64.62,-31.90 63.66,-32.99 62.78,-34.11 61.98,-35.26 61.27,-36.42 60.64,-37.61 60.09,-38.83 59.63,-40.06 59.25,-41.32 58.95,-42.60 58.74,-43.91 58.61,-45.24 58.56,-46.59 58.60,-47.96 58.72,-49.36 58.92,-50.78 59.21,-52.23 59.58,-53.69"/>
        <lane id=":j0_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.83" length="23.91" width="4.65" shape="69.83,-33.29 68.92,-34.11 68.08,-34.95 67.30,-35.80 66.60,-36.68 65.96,-37.59 65.38,-38.51 64.88,-39.45 64.44,-40.42 64.07,-41.41 63.77,-42.42 63.53,-43.45 63.36,-44.50 63.26,-45.57 63.22,-46.66 63.26,-47.78 63.36,-48.92 63.52,-50.08 63.76,-51.26 64.06,-52.46"/>
    </edge>
    <edge id=":j0_3" function="internal">
        <lane id=":j0_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.70" length="13.46" width="4.65" shape="50.71,-44.47 51.41,-44.67 52.09,-44.91 52.74,-45.18 53.37,-45.48 53.96,-45.81 54.53,-46.17 55.08,-46.56 55.60,-46.98 56.09,-47.44 56.56,-47.92 57.00,-48.44 57.41,-48.99 57.80,-49.57 58.16,-50.18 58.50,-50.82 58.81,-51.49 59.09,-52.19 59.35,-52.93 59.58,-53.69"/>
        <lane id=":j0_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="17.84" width="4.65" shape="51.66,-40.89 52.68,-41.19 53.66,-41.52 54.61,-41.88 55.51,-42.28 56.37,-42.71 57.18,-43.18 57.96,-43.68 58.70,-44.22 59.39,-44.80 60.04,-45.41 60.65,-46.05 61.22,-46.73 61.75,-47.44 62.24,-48.19 62.69,-48.97 63.09,-49.79 63.46,-50.65 63.78,-51.53 64.06,-52.46"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.96" length="8.09" width="5.00" shape="142.17,-57.45 141.60,-57.23 141.10,-57.02 140.65,-56.82 140.25,-56.63 139.89,-56.45 139.56,-56.26 139.25,-56.09 138.97,-55.91 138.69,-55.73 138.42,-55.56 138.15,-55.39 137.86,-55.21 137.56,-55.03 137.23,-54.85 136.87,-54.66 136.47,-54.46 136.02,-54.26 135.52,-54.05 134.96,-53.83"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.01" width="3.60" shape="141.01,-60.59 133.57,-57.60"/>
        <lane id=":j10_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.01" width="3.38" shape="139.84,-63.73 132.37,-60.88"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.38" length="8.01" width="4.00" shape="129.21,-69.49 136.92,-71.64"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.41" length="8.47" width="3.60" shape="129.93,-67.53 130.52,-67.73 131.06,-67.87 131.55,-67.96 132.01,-68.01 132.43,-68.02 132.82,-68.00 133.20,-67.96 133.56,-67.91 133.91,-67.84 134.26,-67.77 134.61,-67.70 134.97,-67.64 135.34,-67.60 135.74,-67.59 136.16,-67.60 136.62,-67.65 137.11,-67.74 137.65,-67.88 138.24,-68.08"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.78" length="9.92" width="4.65" shape="75.31,-74.75 75.52,-74.31 75.75,-73.88 76.01,-73.47 76.29,-73.09 76.59,-72.72 76.91,-72.37 77.26,-72.04 77.63,-71.73 78.03,-71.44 78.45,-71.17 78.89,-70.92 79.35,-70.69 79.84,-70.47 80.35,-70.28 80.88,-70.10 81.44,-69.95 82.02,-69.81 82.62,-69.70 83.25,-69.60"/>
        <lane id=":j2_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.01" length="14.37" width="4.65" shape="71.64,-73.16 71.98,-72.43 72.34,-71.73 72.74,-71.07 73.15,-70.44 73.60,-69.84 74.07,-69.28 74.57,-68.75 75.09,-68.25 75.64,-67.79 76.22,-67.36 76.82,-66.96 77.46,-66.60 78.11,-66.27 78.80,-65.98 79.51,-65.71 80.25,-65.48 81.01,-65.29 81.80,-65.12 82.62,-64.99"/>
    </edge>
    <edge id=":j2_2" function="internal">
        <lane id=":j2_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.32" length="10.89" width="5.50" shape="62.79,-60.44 63.23,-61.09 63.65,-61.73 64.03,-62.35 64.38,-62.96 64.69,-63.56 64.97,-64.14 65.21,-64.71 65.43,-65.27 65.61,-65.81 65.75,-66.34 65.86,-66.86 65.94,-67.36 65.98,-67.85 65.99,-68.33 65.97,-68.79 65.91,-69.24 65.82,-69.68 65.70,-70.10 65.54,-70.51"/>
    </edge>
    <edge id=":j2_3" function="internal">
        <lane id=":j2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.12" length="21.17" width="4.65" shape="62.79,-60.44 63.61,-61.55 64.46,-62.59 65.34,-63.57 66.25,-64.47 67.19,-65.30 68.16,-66.06 69.15,-66.76 70.17,-67.38 71.22,-67.93 72.30,-68.41 73.40,-68.83 74.53,-69.17 75.69,-69.44 76.88,-69.64 78.10,-69.77 79.34,-69.84 80.62,-69.83 81.92,-69.75 83.25,-69.60"/>
        <lane id=":j2_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="21.17" width="4.65" shape="66.58,-57.75 67.23,-58.63 67.90,-59.45 68.60,-60.22 69.31,-60.93 70.05,-61.59 70.81,-62.19 71.59,-62.74 72.39,-63.23 73.21,-63.66 74.06,-64.04 74.92,-64.37 75.81,-64.64 76.72,-64.86 77.65,-65.02 78.60,-65.12 79.57,-65.17 80.57,-65.17 81.58,-65.11 82.62,-64.99"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.17" length="4.01" width="3.35" shape="28.20,-25.82 27.91,-25.76 27.64,-25.72 27.40,-25.69 27.19,-25.69 26.98,-25.69 26.80,-25.71 26.62,-25.73 26.45,-25.76 26.29,-25.79 26.13,-25.82 25.97,-25.86 25.80,-25.88 25.62,-25.90 25.44,-25.92 25.24,-25.92 25.02,-25.90 24.78,-25.87 24.52,-25.83 24.23,-25.76"/>
    </edge>
    <edge id=":j3_1" function="internal">
        <lane id=":j3_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.45" length="4.10" width="3.35" shape="27.35,-28.62 27.06,-28.56 26.80,-28.52 26.56,-28.51 26.34,-28.52 26.14,-28.55 25.95,-28.59 25.77,-28.64 25.61,-28.71 25.44,-28.78 25.28,-28.85 25.12,-28.91 24.95,-28.98 24.77,-29.03 24.59,-29.07 24.38,-29.10 24.17,-29.11 23.93,-29.10 23.66,-29.06 23.37,-29.00"/>
    </edge>
    <edge id=":j3_2" function="internal">
        <lane id=":j3_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.68" length="3.41" width="5.00" shape="20.60,-39.46 20.84,-39.53 21.06,-39.60 21.25,-39.67 21.42,-39.75 21.57,-39.83 21.71,-39.91 21.83,-39.99 21.95,-40.07 22.06,-40.15 22.18,-40.24 22.29,-40.32 22.40,-40.40 22.53,-40.49 22.66,-40.57 22.82,-40.65 22.98,-40.74 23.17,-40.82 23.39,-40.90 23.63,-40.97"/>
    </edge>
    <edge id=":j3_3" function="internal">
        <lane id=":j3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.92" length="3.51" width="3.90" shape="21.48,-36.12 21.73,-36.19 21.95,-36.26 22.15,-36.34 22.32,-36.41 22.48,-36.49 22.62,-36.57 22.75,-36.65 22.87,-36.73 22.99,-36.81 23.10,-36.89 23.22,-36.96 23.34,-37.04 23.47,-37.12 23.61,-37.20 23.77,-37.28 23.94,-37.35 24.14,-37.43 24.36,-37.50 24.61,-37.57"/>
        <lane id=":j3_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.60" length="3.51" width="3.50" shape="22.32,-32.98 25.72,-34.04"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.67" length="12.73" width="4.65" shape="111.99,-49.63 111.25,-49.34 110.54,-49.03 109.85,-48.71 109.20,-48.37 108.58,-48.01 107.99,-47.64 107.43,-47.24 106.91,-46.83 106.41,-46.41 105.94,-45.96 105.51,-45.50 105.10,-45.02 104.73,-44.52 104.39,-44.01 104.08,-43.48 103.80,-42.93 103.55,-42.37 103.33,-41.78 103.15,-41.18"/>
        <lane id=":j4_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.78" length="16.62" width="4.65" shape="110.79,-52.90 109.73,-52.50 108.72,-52.08 107.76,-51.64 106.84,-51.18 105.98,-50.71 105.15,-50.23 104.38,-49.72 103.65,-49.21 102.96,-48.67 102.32,-48.12 101.73,-47.55 101.19,-46.97 100.69,-46.37 100.24,-45.76 99.83,-45.13 99.47,-44.48 99.16,-43.82 98.89,-43.14 98.67,-42.44"/>
    </edge>
    <edge id=":j4_2" function="internal">
        <lane id=":j4_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.97" length="12.55" width="5.00" shape="96.99,-63.06 97.61,-62.50 98.23,-61.99 98.84,-61.51 99.45,-61.08 100.06,-60.68 100.67,-60.33 101.28,-60.02 101.88,-59.76 102.48,-59.53 103.08,-59.35 103.67,-59.20 104.26,-59.10 104.85,-59.04 105.44,-59.03 106.02,-59.05 106.60,-59.11 107.18,-59.22 107.76,-59.37 108.33,-59.56"/>
    </edge>
    <edge id=":j4_3" function="internal">
        <lane id=":j4_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.18" length="21.50" width="4.65" shape="96.99,-63.06 97.98,-62.10 98.89,-61.11 99.73,-60.10 100.50,-59.07 101.20,-58.02 101.82,-56.95 102.36,-55.86 102.84,-54.75 103.24,-53.62 103.56,-52.47 103.81,-51.30 103.99,-50.11 104.09,-48.89 104.12,-47.66 104.07,-46.41 103.95,-45.13 103.76,-43.84 103.49,-42.52 103.15,-41.18"/>
        <lane id=":j4_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.60" length="21.50" width="4.65" shape="93.82,-59.66 94.59,-58.90 95.32,-58.12 95.98,-57.33 96.58,-56.52 97.13,-55.69 97.62,-54.85 98.05,-53.99 98.42,-53.12 98.73,-52.23 98.99,-51.32 99.19,-50.40 99.33,-49.46 99.41,-48.51 99.43,-47.54 99.39,-46.55 99.30,-45.55 99.15,-44.53 98.94,-43.49 98.67,-42.44"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.07" length="10.99" width="4.65" shape="88.17,-18.79 87.92,-19.34 87.65,-19.86 87.35,-20.35 87.03,-20.82 86.69,-21.26 86.33,-21.67 85.95,-22.06 85.54,-22.43 85.11,-22.76 84.66,-23.08 84.19,-23.36 83.69,-23.62 83.17,-23.86 82.63,-24.07 82.07,-24.25 81.49,-24.40 80.88,-24.54 80.26,-24.64 79.61,-24.72"/>
        <lane id=":j6_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.02" length="15.61" width="4.65" shape="91.85,-20.38 91.46,-21.22 91.05,-22.01 90.62,-22.77 90.15,-23.48 89.67,-24.16 89.15,-24.79 88.61,-25.39 88.04,-25.94 87.45,-26.45 86.83,-26.92 86.18,-27.35 85.51,-27.75 84.81,-28.10 84.09,-28.41 83.34,-28.67 82.56,-28.90 81.75,-29.09 80.92,-29.24 80.07,-29.35"/>
    </edge>
    <edge id=":j6_2" function="internal">
        <lane id=":j6_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.18" length="11.01" width="4.80" shape="99.27,-33.26 98.89,-32.73 98.53,-32.19 98.22,-31.65 97.93,-31.11 97.68,-30.57 97.47,-30.03 97.28,-29.49 97.14,-28.94 97.02,-28.40 96.94,-27.85 96.89,-27.31 96.88,-26.76 96.90,-26.22 96.95,-25.67 97.04,-25.12 97.16,-24.57 97.31,-24.02 97.50,-23.47 97.72,-22.92"/>
    </edge>
    <edge id=":j6_3" function="internal">
        <lane id=":j6_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.34" length="20.13" width="4.65" shape="99.27,-33.26 98.49,-32.27 97.68,-31.33 96.84,-30.45 95.97,-29.64 95.07,-28.88 94.15,-28.19 93.20,-27.55 92.22,-26.98 91.21,-26.47 90.18,-26.02 89.11,-25.63 88.02,-25.30 86.91,-25.04 85.76,-24.83 84.58,-24.69 83.38,-24.60 82.15,-24.58 80.89,-24.62 79.61,-24.72"/>
        <lane id=":j6_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.60" length="20.13" width="4.65" shape="95.55,-36.05 94.93,-35.27 94.29,-34.53 93.63,-33.84 92.95,-33.20 92.25,-32.61 91.52,-32.07 90.77,-31.57 90.00,-31.12 89.21,-30.72 88.39,-30.37 87.56,-30.06 86.70,-29.80 85.82,-29.60 84.91,-29.43 83.99,-29.32 83.04,-29.26 82.07,-29.24 81.08,-29.27 80.07,-29.35"/>
    </edge>

    <edge id="e0" from="j1" to="j3" priority="1">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.61" width="3.60" shape="9.38,-36.48 20.60,-39.46"/>
        <lane id="e0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.61" width="3.30" shape="10.26,-33.15 21.48,-36.12"/>
        <lane id="e0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.61" width="3.20" shape="11.09,-30.01 22.32,-32.98"/>
    </edge>
    <edge id="e0r" from="j3" to="j1" priority="1">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.62" width="3.35" customShape="1" shape="24.23,-25.76 13.00,-22.78"/>
        <lane id="e0r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.62" width="3.35" customShape="1" shape="23.37,-29.00 12.15,-26.02"/>
    </edge>
    <edge id="e1" from="j3" to="j0" priority="1" shape="26.00,-32.30 52.10,-39.20">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.91" width="3.90" shape="24.61,-37.57 50.71,-44.47"/>
        <lane id="e1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.91" width="3.50" shape="25.72,-34.04 51.66,-40.89"/>
    </edge>
    <edge id="e13r" from="j0" to="j2" priority="1" shape="66.30,-51.84 66.46,-52.42 66.61,-52.89 66.78,-53.36 66.97,-53.83 67.17,-54.28 67.40,-54.73 67.64,-55.16 67.91,-55.59 68.19,-56.00 68.48,-56.41">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="6.71" width="4.65" shape="59.58,-53.69 59.77,-54.40 60.01,-55.14 60.27,-55.85 60.55,-56.55 60.88,-57.29 61.25,-58.02 61.64,-58.72 62.07,-59.41 62.46,-59.98 62.79,-60.44"/>
        <lane id="e13r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="6.71" width="4.65" shape="64.06,-52.46 64.23,-53.08 64.41,-53.64 64.61,-54.19 64.83,-54.74 65.07,-55.28 65.35,-55.83 65.64,-56.35 65.96,-56.86 66.28,-57.33 66.58,-57.75"/>
    </edge>
    <edge id="e17r" from="j2" to="j4" priority="1" shape="82.31,-62.69 82.90,-62.61 83.39,-62.53 83.88,-62.44 84.37,-62.32 84.86,-62.20 85.34,-62.06 85.81,-61.91 86.28,-61.74 86.75,-61.56 87.21,-61.36 87.66,-61.15 88.11,-60.93 88.55,-60.69 88.99,-60.45 89.41,-60.19 89.83,-59.91 90.24,-59.63 90.64,-59.33 91.04,-59.02 91.42,-58.70 91.79,-58.37 92.23,-57.96">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.05" width="4.65" shape="83.25,-69.60 83.92,-69.51 84.58,-69.40 85.34,-69.26 86.03,-69.09 86.67,-68.94 87.38,-68.73 88.06,-68.51 88.71,-68.28 89.39,-68.02 90.08,-67.72 90.67,-67.44 91.31,-67.13 91.89,-66.81 92.50,-66.48 93.18,-66.06 93.73,-65.69 94.30,-65.30 94.87,-64.88 95.42,-64.45 95.99,-63.97 96.49,-63.52 96.99,-63.06"/>
        <lane id="e17r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.05" width="4.65" shape="82.62,-64.99 83.24,-64.91 83.79,-64.82 84.37,-64.71 84.92,-64.58 85.46,-64.45 86.02,-64.28 86.56,-64.11 87.09,-63.92 87.63,-63.71 88.17,-63.48 88.66,-63.25 89.18,-63.00 89.66,-62.73 90.16,-62.46 90.67,-62.15 91.13,-61.84 91.59,-61.52 92.05,-61.18 92.50,-60.83 92.94,-60.46 93.36,-60.09 93.82,-59.66"/>
    </edge>
    <edge id="e1r" from="j0" to="j3" priority="1" shape="52.10,-39.20 26.00,-32.30">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.63" width="4.60" customShape="1" shape="53.10,-35.43 27.35,-28.62"/>
    </edge>
    <edge id="e21r" from="j4" to="j6" priority="1" shape="96.43,-43.07 96.27,-42.50 96.12,-42.02 95.96,-41.55 95.78,-41.08 95.58,-40.62 95.37,-40.16 95.15,-39.72 94.91,-39.28 94.65,-38.85 94.39,-38.43 94.10,-38.01 93.81,-37.61 93.69,-37.45">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.02" width="4.65" shape="103.15,-41.18 102.96,-40.52 102.75,-39.86 102.52,-39.18 102.24,-38.44 101.95,-37.78 101.66,-37.15 101.33,-36.49 100.96,-35.80 100.60,-35.21 100.23,-34.61 99.79,-33.98 99.44,-33.49 99.27,-33.26"/>
        <lane id="e21r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.02" width="4.65" shape="98.67,-42.44 98.50,-41.84 98.33,-41.30 98.15,-40.76 97.93,-40.20 97.70,-39.67 97.47,-39.16 97.21,-38.64 96.93,-38.12 96.63,-37.64 96.34,-37.16 96.00,-36.67 95.69,-36.24 95.55,-36.05"/>
    </edge>
    <edge id="e25r" from="j6" to="j0" priority="1" shape="80.30,-31.66 79.80,-31.71 79.31,-31.76 78.81,-31.81 78.31,-31.88 77.82,-31.95 77.33,-32.04 76.84,-32.14 76.35,-32.26 75.77,-32.43 75.30,-32.59 74.84,-32.78 74.38,-32.98 73.93,-33.20 73.50,-33.45 73.07,-33.71 72.66,-33.99 72.25,-34.28 71.86,-34.60 71.49,-34.93 71.35,-35.05">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.63" width="4.65" shape="79.61,-24.72 79.10,-24.77 78.61,-24.82 77.98,-24.88 77.33,-24.97 76.70,-25.07 76.00,-25.19 75.31,-25.33 74.53,-25.53 73.68,-25.78 72.84,-26.06 72.12,-26.36 71.46,-26.65 70.64,-27.05 69.94,-27.45 69.30,-27.84 68.68,-28.26 68.02,-28.73 67.33,-29.30 66.79,-29.77"/>
        <lane id="e25r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="12.63" width="4.65" shape="80.07,-29.35 79.57,-29.40 79.08,-29.45 78.53,-29.50 77.98,-29.58 77.45,-29.66 76.89,-29.76 76.33,-29.87 75.74,-30.02 75.07,-30.21 74.48,-30.41 73.93,-30.64 73.41,-30.87 72.83,-31.15 72.31,-31.45 71.81,-31.75 71.33,-32.08 70.84,-32.43 70.35,-32.83 69.95,-33.19 69.83,-33.29"/>
    </edge>
    <edge id="e2r" from="j3" to="j5" priority="1" shape="24.35,-38.58 35.36,-41.90 36.32,-42.19 37.27,-42.48 37.75,-42.63 38.23,-42.79 38.70,-42.94 39.18,-43.10 39.65,-43.27 40.12,-43.43 40.59,-43.60 41.06,-43.78 41.52,-43.96 41.98,-44.15 42.45,-44.35 42.90,-44.55 43.36,-44.76 43.81,-44.97 44.26,-45.19 44.70,-45.42 45.14,-45.66 45.58,-45.91 46.00,-46.16 46.43,-46.43 46.85,-46.70 47.26,-46.98 47.67,-47.27 48.07,-47.56 48.47,-47.87 48.86,-48.18 49.25,-48.50 49.63,-48.83 50.00,-49.16 50.36,-49.50 50.72,-49.85 51.07,-50.20 51.42,-50.57 51.76,-50.93 52.09,-51.31 52.41,-51.69 52.73,-52.08 53.04,-52.47 53.34,-52.87 53.63,-53.28 53.91,-53.69 54.19,-54.11 54.46,-54.53 54.72,-54.95 54.97,-55.39 55.21,-55.82 55.45,-56.26 55.68,-56.71 55.90,-57.16 56.12,-57.61 56.33,-58.06 56.54,-58.51 56.95,-59.42 57.56,-60.79 57.76,-61.25 57.96,-61.71 58.16,-62.17 58.35,-62.63 58.54,-63.10 58.72,-63.56 58.89,-64.03 59.06,-64.50 59.22,-64.98 59.37,-65.45 59.51,-65.93 59.64,-66.41 59.77,-66.90 59.89,-67.38 59.99,-67.87 60.09,-68.36 60.18,-68.85 60.27,-69.35 60.34,-69.84 60.41,-70.34 60.46,-70.83 60.51,-71.33 60.55,-71.83 60.58,-72.33 60.60,-72.83 60.61,-73.33 60.61,-73.83 60.61,-74.33 60.59,-74.83 60.57,-75.33 60.54,-75.83 60.50,-76.33 60.45,-76.82 60.39,-77.32 60.32,-77.82 60.25,-78.31 60.16,-78.80 60.07,-79.29 59.97,-79.78 59.86,-80.27 59.74,-80.76 59.61,-81.24 59.48,-81.72 59.33,-82.20 59.18,-82.68 59.02,-83.15 58.85,-83.62 58.67,-84.09 58.49,-84.55 57.22,-87.63">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="65.66" width="5.00" shape="23.63,-40.97 34.64,-44.29 35.59,-44.58 36.53,-44.87 36.98,-45.01 37.45,-45.17 37.92,-45.32 38.36,-45.46 38.82,-45.63 39.29,-45.79 39.72,-45.94 40.16,-46.11 40.59,-46.28 41.01,-46.46 41.45,-46.64 41.87,-46.83 42.31,-47.03 42.73,-47.23 43.13,-47.42 43.52,-47.63 43.92,-47.84 44.32,-48.07 44.70,-48.29 45.09,-48.54 45.47,-48.78 45.83,-49.03 46.21,-49.30 46.57,-49.56 46.93,-49.84 47.29,-50.12 47.64,-50.41 47.98,-50.71 48.31,-51.00 48.63,-51.30 48.96,-51.63 49.28,-51.94 49.60,-52.29 49.91,-52.61 50.19,-52.93 50.49,-53.29 50.79,-53.65 51.06,-54.00 51.32,-54.34 51.58,-54.71 51.84,-55.09 52.10,-55.48 52.35,-55.86 52.57,-56.23 52.79,-56.62 53.02,-57.03 53.24,-57.43 53.44,-57.83 53.65,-58.26 53.86,-58.69 54.06,-59.12 54.27,-59.55 54.67,-60.44 55.27,-61.80 55.47,-62.25 55.67,-62.71 55.86,-63.15 56.04,-63.58 56.22,-64.02 56.38,-64.44 56.54,-64.88 56.70,-65.32 56.84,-65.76 56.98,-66.18 57.10,-66.61 57.23,-67.06 57.35,-67.52 57.45,-67.93 57.54,-68.37 57.64,-68.84 57.72,-69.30 57.80,-69.75 57.86,-70.19 57.93,-70.64 57.97,-71.08 58.02,-71.55 58.06,-72.00 58.08,-72.45 58.10,-72.90 58.11,-73.35 58.11,-73.83 58.11,-74.28 58.09,-74.73 58.07,-75.21 58.05,-75.66 58.01,-76.10 57.97,-76.54 57.91,-77.00 57.84,-77.47 57.78,-77.91 57.70,-78.35 57.62,-78.81 57.53,-79.26 57.43,-79.70 57.32,-80.14 57.20,-80.59 57.08,-81.02 56.94,-81.45 56.80,-81.90 56.66,-82.32 56.51,-82.75 56.34,-83.19 56.18,-83.60 54.91,-86.68"/>
    </edge>
    <edge id="e3" from="j7" to="j2" priority="1" shape="62.29,-89.92 69.90,-72.40">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.10" width="4.20" shape="67.70,-92.27 75.31,-74.75"/>
        <lane id="e3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.10" width="3.80" shape="64.03,-90.68 71.64,-73.16"/>
    </edge>
    <edge id="e3r" from="j2" to="j7" priority="1" shape="69.90,-72.40 62.29,-89.92">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.10" width="5.50" customShape="1" shape="65.54,-70.51 57.93,-88.03"/>
    </edge>
    <edge id="e4r" from="j8" to="j10" priority="1" shape="68.41,-92.43 68.63,-91.98 68.85,-91.53 69.08,-91.09 69.31,-90.64 69.55,-90.20 69.80,-89.77 70.05,-89.34 70.31,-88.91 70.58,-88.49 70.86,-88.07 71.14,-87.66 71.42,-87.25 71.72,-86.84 72.01,-86.44 72.32,-86.05 72.63,-85.66 72.95,-85.27 73.27,-84.89 73.60,-84.51 73.94,-84.14 74.28,-83.78 74.62,-83.41 74.98,-83.06 75.33,-82.71 75.70,-82.37 76.06,-82.03 76.44,-81.70 76.82,-81.37 77.20,-81.05 77.59,-80.73 77.98,-80.42 78.38,-80.12 78.78,-79.82 79.19,-79.53 79.60,-79.25 80.02,-78.97 80.44,-78.70 81.79,-77.85 82.64,-77.31 83.48,-76.78 84.33,-76.26 85.19,-75.74 85.61,-75.48 86.04,-75.22 86.47,-74.97 86.90,-74.71 87.34,-74.46 87.77,-74.21 88.21,-73.97 88.64,-73.72 89.08,-73.48 89.52,-73.25 89.96,-73.01 90.41,-72.78 90.85,-72.56 91.30,-72.33 91.75,-72.11 92.20,-71.90 92.65,-71.68 93.11,-71.47 93.56,-71.27 94.02,-71.07 94.48,-70.87 94.94,-70.67 95.40,-70.48 95.87,-70.30 96.33,-70.11 96.80,-69.93 97.27,-69.76 97.74,-69.58 98.21,-69.42 98.68,-69.25 99.15,-69.09 99.63,-68.93 100.10,-68.78 100.58,-68.63 101.06,-68.49 101.54,-68.34 102.02,-68.21 102.50,-68.07 102.98,-67.94 103.47,-67.82 103.95,-67.69 104.44,-67.57 104.92,-67.46 105.41,-67.35 105.90,-67.24 106.39,-67.14 106.88,-67.04 107.37,-66.94 107.86,-66.85 108.35,-66.77 108.85,-66.68 109.34,-66.60 109.83,-66.53 110.33,-66.46 110.82,-66.39 111.32,-66.33 111.82,-66.27 112.31,-66.21 112.81,-66.16 113.31,-66.11 113.81,-66.07 114.31,-66.03 114.80,-65.99 115.30,-65.96 115.80,-65.93 116.30,-65.91 116.80,-65.89 117.30,-65.87 117.80,-65.86 118.30,-65.85 119.40,-65.84 119.90,-65.84 120.40,-65.84 120.90,-65.84 121.40,-65.85 121.90,-65.86 122.40,-65.88 122.90,-65.90 123.40,-65.93 123.67,-65.95 124.17,-65.99 124.66,-66.04 125.16,-66.10 125.66,-66.17 126.15,-66.24 126.64,-66.33 127.14,-66.42 127.63,-66.52 128.11,-66.62 128.60,-66.74 129.08,-66.86 129.57,-66.99 130.05,-67.13 130.52,-67.28 131.00,-67.44 131.47,-67.60 131.94,-67.77">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="67.33" width="5.00" shape="70.66,-93.53 70.88,-93.08 71.08,-92.66 71.30,-92.24 71.52,-91.81 71.73,-91.43 71.96,-91.03 72.20,-90.62 72.43,-90.23 72.67,-89.86 72.93,-89.47 73.20,-89.07 73.46,-88.69 73.74,-88.31 74.00,-87.95 74.28,-87.61 74.57,-87.23 74.87,-86.87 75.17,-86.51 75.46,-86.18 75.77,-85.84 76.11,-85.48 76.41,-85.15 76.74,-84.84 77.06,-84.51 77.40,-84.20 77.74,-83.88 78.08,-83.59 78.44,-83.27 78.80,-82.97 79.16,-82.67 79.51,-82.40 79.88,-82.12 80.25,-81.84 80.62,-81.58 81.00,-81.32 81.39,-81.06 81.78,-80.81 83.13,-79.96 83.98,-79.42 84.80,-78.90 85.63,-78.40 86.49,-77.87 86.91,-77.61 87.32,-77.37 87.75,-77.12 88.16,-76.87 88.59,-76.63 89.00,-76.39 89.44,-76.15 89.87,-75.90 90.26,-75.69 90.70,-75.46 91.13,-75.22 91.54,-75.01 91.98,-74.79 92.42,-74.57 92.83,-74.37 93.28,-74.16 93.72,-73.94 94.14,-73.75 94.57,-73.56 95.02,-73.36 95.48,-73.16 95.92,-72.97 96.32,-72.80 96.79,-72.62 97.25,-72.43 97.67,-72.27 98.14,-72.10 98.59,-71.93 99.04,-71.78 99.51,-71.61 99.95,-71.46 100.41,-71.31 100.85,-71.16 101.30,-71.02 101.78,-70.88 102.24,-70.74 102.70,-70.62 103.18,-70.48 103.60,-70.36 104.09,-70.24 104.57,-70.11 105.02,-70.00 105.47,-69.90 105.96,-69.79 106.42,-69.68 106.89,-69.59 107.38,-69.49 107.85,-69.39 108.29,-69.31 108.77,-69.23 109.27,-69.14 109.72,-69.07 110.18,-69.01 110.68,-68.94 111.15,-68.87 111.62,-68.81 112.12,-68.75 112.59,-68.69 113.06,-68.65 113.53,-68.60 114.01,-68.56 114.51,-68.52 114.98,-68.48 115.45,-68.46 115.92,-68.43 116.40,-68.41 116.90,-68.39 117.37,-68.37 117.85,-68.36 118.33,-68.35 119.42,-68.34 119.90,-68.34 120.40,-68.34 120.88,-68.34 121.35,-68.35 121.83,-68.36 122.30,-68.38 122.78,-68.40 123.24,-68.42 123.48,-68.44 123.94,-68.48 124.38,-68.52 124.84,-68.58 125.31,-68.65 125.75,-68.71 126.19,-68.79 126.67,-68.88 127.13,-68.97 127.56,-69.06 128.00,-69.17 128.46,-69.28 128.90,-69.40 129.21,-69.49"/>
    </edge>
    <edge id="e5" from="j9" to="j10" priority="1">
        <lane id="e5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.99" width="3.20" shape="151.53,-60.90 142.17,-57.45"/>
        <lane id="e5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.99" width="3.50" shape="150.37,-64.05 141.01,-60.59"/>
        <lane id="e5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.99" width="3.20" shape="149.21,-67.19 139.84,-63.73"/>
    </edge>
    <edge id="e5r" from="j10" to="j9" priority="1">
        <lane id="e5r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.99" width="4.00" customShape="1" shape="136.92,-71.64 146.30,-75.10"/>
        <lane id="e5r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.99" width="3.60" customShape="1" shape="138.24,-68.08 147.61,-71.53"/>
    </edge>
    <edge id="e6" from="j10" to="j4" priority="1" shape="133.65,-63.15 110.20,-54.49">
        <lane id="e6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.01" width="3.60" shape="133.57,-57.60 111.99,-49.63"/>
        <lane id="e6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.01" width="3.38" shape="132.37,-60.88 110.79,-52.90"/>
    </edge>
    <edge id="e6r" from="j4" to="j10" priority="1" shape="110.20,-54.49 133.65,-63.15">
        <lane id="e6r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.02" width="5.00" customShape="1" shape="108.33,-59.56 129.93,-67.53"/>
    </edge>
    <edge id="e7r" from="j10" to="j11" priority="1" shape="135.98,-56.87 134.10,-56.18 133.17,-55.83 132.23,-55.48 131.30,-55.12 130.83,-54.94 130.36,-54.76 129.90,-54.57 129.44,-54.38 128.97,-54.19 128.51,-54.00 128.05,-53.80 127.59,-53.61 127.14,-53.40 126.68,-53.20 126.23,-52.99 125.78,-52.77 125.33,-52.56 124.88,-52.33 124.43,-52.11 123.99,-51.87 123.55,-51.64 123.11,-51.40 122.68,-51.15 122.24,-50.90 121.82,-50.64 121.39,-50.38 120.97,-50.11 120.55,-49.83 120.14,-49.55 119.73,-49.26 119.33,-48.97 118.93,-48.66 118.53,-48.36 118.15,-48.04 117.76,-47.72 117.39,-47.39 117.01,-47.06 116.65,-46.72 116.29,-46.37 115.94,-46.01 115.60,-45.65 115.26,-45.28 114.93,-44.90 114.61,-44.52 114.29,-44.13 113.99,-43.74 113.69,-43.34 113.39,-42.93 113.11,-42.52 112.84,-42.10 112.57,-41.68 112.04,-40.83 111.78,-40.40 111.52,-39.97 111.27,-39.54 111.02,-39.11 110.78,-38.67 110.54,-38.23 110.30,-37.79 110.07,-37.35 109.84,-36.91 109.62,-36.46 109.40,-36.01 109.18,-35.56 108.97,-35.11 108.76,-34.65 108.56,-34.19 108.36,-33.73 108.17,-33.27 107.98,-32.81 107.80,-32.34 107.62,-31.88 107.44,-31.41 107.27,-30.94 107.10,-30.47 106.94,-30.00 106.78,-29.52 106.63,-29.05 106.48,-28.57 106.33,-28.09 106.19,-27.61 106.06,-27.13 105.93,-26.65 105.80,-26.16 105.68,-25.68 105.56,-25.19 105.45,-24.70 105.34,-24.22 105.24,-23.73 105.14,-23.24 105.05,-22.75 104.94,-22.16 104.85,-21.66 104.77,-21.17 104.69,-20.68 104.62,-20.13 104.56,-19.63 104.51,-19.14 104.47,-18.64 104.43,-18.14 104.41,-17.64 104.40,-17.14 104.39,-16.64 104.40,-16.14 104.41,-15.64 104.43,-15.14 104.47,-14.64 104.51,-14.14 104.56,-13.65 104.62,-13.15 104.69,-12.65 104.76,-12.16 104.85,-11.67 104.94,-11.18 105.05,-10.69 105.16,-10.20 105.28,-9.72 105.41,-9.23 105.55,-8.75 105.69,-8.27 105.84,-7.79 105.99,-7.32 106.15,-6.84 106.32,-6.37 106.48,-5.90 106.65,-5.43 106.83,-4.96 107.01,-4.50 107.18,-4.03 107.69,-2.72">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.57" width="5.00" shape="134.96,-53.83 134.05,-53.49 133.12,-53.14 132.20,-52.79 131.72,-52.61 131.28,-52.44 130.85,-52.26 130.39,-52.07 129.92,-51.88 129.49,-51.70 129.03,-51.50 128.60,-51.32 128.17,-51.12 127.71,-50.92 127.31,-50.73 126.86,-50.51 126.43,-50.31 126.00,-50.09 125.58,-49.89 125.17,-49.66 124.73,-49.43 124.34,-49.22 123.93,-48.98 123.52,-48.75 123.12,-48.51 122.71,-48.26 122.34,-48.02 121.95,-47.76 121.57,-47.50 121.19,-47.23 120.83,-46.97 120.45,-46.67 120.09,-46.40 119.75,-46.12 119.38,-45.82 119.04,-45.51 118.69,-45.21 118.38,-44.92 118.06,-44.60 117.74,-44.28 117.43,-43.95 117.12,-43.61 116.83,-43.28 116.53,-42.92 116.25,-42.57 115.98,-42.23 115.70,-41.85 115.43,-41.49 115.19,-41.14 114.94,-40.75 114.69,-40.35 114.17,-39.52 113.92,-39.11 113.67,-38.69 113.43,-38.28 113.20,-37.88 112.97,-37.47 112.73,-37.03 112.51,-36.61 112.29,-36.19 112.07,-35.78 111.87,-35.36 111.65,-34.91 111.44,-34.48 111.24,-34.06 111.04,-33.63 110.85,-33.19 110.66,-32.75 110.48,-32.32 110.30,-31.89 110.13,-31.44 109.95,-30.98 109.78,-30.54 109.62,-30.09 109.46,-29.64 109.31,-29.20 109.16,-28.74 109.01,-28.30 108.87,-27.82 108.72,-27.37 108.60,-26.93 108.47,-26.48 108.34,-26.00 108.22,-25.54 108.11,-25.08 107.99,-24.62 107.89,-24.15 107.78,-23.69 107.69,-23.23 107.59,-22.76 107.51,-22.29 107.40,-21.71 107.31,-21.24 107.24,-20.77 107.16,-20.32 107.10,-19.82 107.04,-19.35 107.00,-18.91 106.96,-18.44 106.93,-17.99 106.91,-17.57 106.90,-17.09 106.89,-16.64 106.90,-16.19 106.91,-15.71 106.93,-15.29 106.96,-14.84 107.00,-14.37 107.04,-13.93 107.10,-13.47 107.17,-13.00 107.23,-12.56 107.31,-12.12 107.39,-11.68 107.49,-11.24 107.59,-10.78 107.70,-10.34 107.82,-9.90 107.95,-9.45 108.08,-8.99 108.22,-8.54 108.37,-8.10 108.51,-7.66 108.68,-7.20 108.84,-6.73 108.99,-6.30 109.16,-5.86 109.35,-5.38 109.52,-4.92 110.02,-3.63"/>
    </edge>
    <edge id="e8" from="j12" to="j6" priority="1" shape="102.41,-0.48 93.50,-21.09">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.46" width="4.40" shape="97.09,1.82 88.17,-18.79"/>
        <lane id="e8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.46" width="3.60" shape="100.76,0.23 91.85,-20.38"/>
    </edge>
    <edge id="e8r" from="j6" to="j12" priority="1" shape="93.50,-21.09 102.41,-0.48">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.46" width="4.80" customShape="1" shape="97.72,-22.92 106.63,-2.31"/>
    </edge>
    <edge id="e9r" from="j13" to="j3" priority="1" shape="96.90,1.90 96.66,1.35 96.46,0.89 96.25,0.44 96.04,-0.01 95.82,-0.46 95.59,-0.91 95.36,-1.35 95.12,-1.79 94.87,-2.22 94.62,-2.66 94.36,-3.09 94.10,-3.51 93.83,-3.93 93.55,-4.35 93.27,-4.76 92.98,-5.17 92.69,-5.58 92.39,-5.98 92.09,-6.38 91.78,-6.77 91.47,-7.16 91.15,-7.54 90.82,-7.92 90.49,-8.29 90.15,-8.67 89.81,-9.03 89.47,-9.39 89.11,-9.75 88.76,-10.10 88.40,-10.44 88.03,-10.78 87.66,-11.12 87.28,-11.45 86.90,-11.77 86.52,-12.09 86.13,-12.41 85.74,-12.72 84.55,-13.64 83.76,-14.25 82.97,-14.85 82.17,-15.46 81.37,-16.06 80.97,-16.36 80.56,-16.65 80.16,-16.95 79.75,-17.24 79.35,-17.53 78.94,-17.81 78.52,-18.10 78.11,-18.38 77.70,-18.66 77.28,-18.94 76.86,-19.21 76.44,-19.48 76.02,-19.75 75.59,-20.01 75.17,-20.27 74.74,-20.53 74.31,-20.79 73.88,-21.04 73.44,-21.29 73.01,-21.53 72.57,-21.78 72.13,-22.02 71.69,-22.25 71.25,-22.49 70.81,-22.72 70.36,-22.95 69.92,-23.17 69.47,-23.39 69.02,-23.61 68.57,-23.83 68.11,-24.04 67.66,-24.25 67.20,-24.45 66.75,-24.66 66.29,-24.86 65.83,-25.05 65.37,-25.24 64.91,-25.43 64.44,-25.62 63.98,-25.80 63.51,-25.98 63.04,-26.16 62.57,-26.33 62.10,-26.50 61.63,-26.67 61.16,-26.83 60.68,-26.99 60.21,-27.15 59.73,-27.30 59.26,-27.45 58.78,-27.60 57.34,-28.04 56.86,-28.18 56.19,-28.37 55.71,-28.50 55.23,-28.63 54.74,-28.76 54.26,-28.87 53.77,-28.99 53.28,-29.10 52.79,-29.20 52.30,-29.30 51.81,-29.40 51.32,-29.49 50.83,-29.58 50.33,-29.66 49.84,-29.74 49.35,-29.81 48.85,-29.88 48.35,-29.94 47.86,-30.00 47.36,-30.05 46.86,-30.10 46.37,-30.14 45.87,-30.18 45.37,-30.22 44.87,-30.25 44.37,-30.27 43.87,-30.29 43.37,-30.31 42.87,-30.32 42.37,-30.33 41.87,-30.33 41.37,-30.33 40.87,-30.32 40.37,-30.30 39.87,-30.29 39.37,-30.26 38.87,-30.24 38.37,-30.21 37.87,-30.17 37.38,-30.13 36.88,-30.08 36.38,-30.03 35.88,-29.98 35.39,-29.92 34.89,-29.85 34.40,-29.78 33.90,-29.71 33.41,-29.63 32.92,-29.54 32.42,-29.46 31.93,-29.36 31.44,-29.27 30.95,-29.17 30.46,-29.06 29.97,-28.95 29.49,-28.84 29.00,-28.73 28.03,-28.50 27.05,-28.27">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="77.56" width="5.30" shape="94.47,2.96 94.23,2.41 94.04,1.98 93.85,1.56 93.65,1.13 93.45,0.73 93.24,0.31 93.02,-0.10 92.81,-0.49 92.57,-0.90 92.33,-1.32 92.10,-1.71 91.86,-2.10 91.61,-2.48 91.35,-2.87 91.09,-3.25 90.82,-3.64 90.55,-4.02 90.27,-4.39 89.99,-4.76 89.71,-5.12 89.42,-5.48 89.14,-5.82 88.83,-6.17 88.51,-6.52 88.20,-6.88 87.88,-7.21 87.57,-7.54 87.24,-7.88 86.91,-8.20 86.59,-8.50 86.24,-8.83 85.89,-9.14 85.56,-9.44 85.19,-9.74 84.83,-10.05 84.46,-10.35 84.11,-10.63 82.93,-11.54 82.15,-12.15 81.37,-12.74 80.57,-13.35 79.78,-13.94 79.41,-14.22 79.00,-14.51 78.60,-14.81 78.21,-15.09 77.82,-15.36 77.44,-15.63 77.02,-15.92 76.62,-16.19 76.22,-16.46 75.83,-16.72 75.43,-16.98 75.01,-17.25 74.62,-17.50 74.21,-17.75 73.79,-18.01 73.37,-18.26 72.96,-18.51 72.56,-18.74 72.14,-18.98 71.71,-19.22 71.28,-19.46 70.88,-19.68 70.44,-19.91 70.00,-20.15 69.59,-20.37 69.16,-20.59 68.75,-20.79 68.31,-21.01 67.86,-21.23 67.44,-21.43 67.00,-21.63 66.57,-21.83 66.11,-22.03 65.66,-22.24 65.26,-22.42 64.82,-22.60 64.36,-22.79 63.91,-22.98 63.46,-23.16 63.02,-23.33 62.56,-23.51 62.12,-23.68 61.67,-23.84 61.20,-24.01 60.75,-24.17 60.31,-24.32 59.83,-24.48 59.39,-24.63 58.93,-24.77 58.46,-24.92 58.00,-25.07 56.57,-25.50 56.13,-25.63 55.48,-25.82 55.02,-25.94 54.54,-26.07 54.10,-26.19 53.65,-26.29 53.16,-26.41 52.72,-26.51 52.26,-26.60 51.77,-26.70 51.31,-26.80 50.84,-26.88 50.38,-26.97 49.91,-27.04 49.44,-27.12 48.98,-27.19 48.51,-27.25 48.03,-27.31 47.57,-27.37 47.10,-27.41 46.62,-27.46 46.16,-27.50 45.66,-27.54 45.18,-27.58 44.74,-27.60 44.26,-27.62 43.76,-27.64 43.29,-27.66 42.82,-27.67 42.34,-27.68 41.87,-27.68 41.40,-27.68 40.95,-27.67 40.45,-27.65 39.98,-27.64 39.50,-27.61 39.00,-27.59 38.56,-27.57 38.08,-27.53 37.62,-27.49 37.14,-27.44 36.64,-27.39 36.17,-27.35 35.74,-27.29 35.26,-27.23 34.77,-27.16 34.30,-27.09 33.86,-27.02 33.37,-26.93 32.89,-26.85 32.43,-26.76 31.94,-26.67 31.51,-26.58 31.04,-26.47 30.56,-26.37 30.08,-26.26 29.60,-26.15 28.64,-25.92 28.20,-25.82"/>
    </edge>

    <junction id="j0" type="priority" x="61.69" y="-41.73" incLanes="e25r_0 e25r_1 e1_0 e1_1" intLanes=":j0_0_0 :j0_1_0 :j0_1_1 :j0_3_0 :j0_3_1" shape="65.27,-28.01 71.35,-35.05 69.03,-37.38 67.31,-39.90 66.17,-42.60 65.63,-45.49 65.67,-48.57 66.30,-51.84 57.34,-54.32 56.63,-52.27 55.73,-50.52 54.64,-49.05 53.36,-47.86 51.88,-46.97 50.21,-46.35 53.69,-33.21 56.92,-33.14 58.77,-32.49 60.78,-31.41 62.95,-29.92">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00010" foes="00010" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="11.50" y="-28.46" incLanes="e0r_0 e0r_1" intLanes="" shape="11.50,-28.46 8.91,-38.22 13.43,-21.16"/>
    <junction id="j10" type="priority" x="133.65" y="-63.15" incLanes="e5_0 e5_1 e5_2 e4r_0 e6r_0" intLanes=":j10_0_0 :j10_1_0 :j10_1_1 :j10_3_0 :j10_4_0" shape="142.72,-55.95 136.23,-73.51 133.37,-72.71 132.32,-72.58 131.27,-72.47 130.01,-72.26 128.35,-71.84 135.82,-51.48 138.47,-52.97 139.27,-53.73 140.08,-54.48 141.14,-55.22">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="j11" type="dead_end" x="107.69" y="-2.72" incLanes="e7r_0" intLanes="" shape="112.35,-4.53 107.69,-2.72"/>
    <junction id="j12" type="dead_end" x="102.41" y="-0.48" incLanes="e8r_0" intLanes="" shape="102.41,-0.48 108.84,-3.26 104.43,-1.35"/>
    <junction id="j13" type="dead_end" x="96.90" y="1.90" incLanes="" intLanes="" shape="96.90,1.90 92.04,4.02"/>
    <junction id="j2" type="priority" x="73.53" y="-64.44" incLanes="e3_0 e3_1 e13r_0 e13r_1" intLanes=":j2_0_0 :j2_0_1 :j2_2_0 :j2_3_0 :j2_3_1" shape="82.31,-62.69 83.56,-71.91 80.63,-72.62 79.47,-73.17 78.52,-73.85 77.77,-74.66 77.24,-75.59 63.02,-69.41 63.33,-67.30 63.11,-66.08 62.62,-64.75 61.88,-63.32 60.89,-61.78 68.48,-56.41 70.33,-58.65 72.36,-60.42 74.57,-61.70 76.97,-62.51 79.55,-62.84">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="j3" type="priority" x="26.00" y="-32.30" incLanes="e9r_0 e1r_0 e0_0 e0_1 e0_2" intLanes=":j3_0_0 :j3_1_0 :j3_2_0 :j3_3_0 :j3_3_1" shape="28.97,-23.28 22.91,-43.37 21.82,-42.68 21.53,-42.26 21.24,-41.85 20.82,-41.48 20.14,-41.20 24.66,-24.14 26.24,-24.05 26.81,-23.73 27.37,-23.40 28.05,-23.20">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="j4" type="priority" x="101.21" y="-52.18" incLanes="e6_0 e6_1 e17r_0 e17r_1" intLanes=":j4_0_0 :j4_0_1 :j4_2_0 :j4_3_0 :j4_3_1" shape="112.62,-47.94 107.46,-61.91 104.62,-61.54 103.16,-61.85 101.66,-62.49 100.13,-63.46 98.57,-64.76 92.23,-57.96 94.19,-55.83 95.65,-53.55 96.60,-51.14 97.05,-48.59 96.99,-45.90 96.43,-43.07 105.38,-40.55 106.85,-43.72 107.93,-45.03 109.26,-46.18 110.82,-47.15">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="j5" type="dead_end" x="57.22" y="-87.63" incLanes="e2r_0" intLanes="" shape="52.60,-85.72 57.22,-87.63"/>
    <junction id="j6" type="priority" x="88.80" y="-29.23" incLanes="e8_0 e8_1 e21r_0 e21r_1" intLanes=":j6_0_0 :j6_0_1 :j6_2_0 :j6_3_0 :j6_3_1" shape="86.15,-17.92 99.92,-23.87 99.28,-26.56 99.35,-27.89 99.68,-29.22 100.28,-30.55 101.13,-31.87 93.69,-37.45 91.94,-35.45 89.99,-33.86 87.86,-32.69 85.53,-31.93 83.01,-31.59 80.30,-31.66 79.37,-22.41 82.38,-21.68 83.60,-21.03 84.64,-20.19 85.49,-19.15">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="j7" type="dead_end" x="62.29" y="-89.92" incLanes="e3r_0" intLanes="" shape="62.29,-89.92 55.41,-86.93 60.45,-89.12"/>
    <junction id="j8" type="dead_end" x="68.41" y="-92.43" incLanes="" intLanes="" shape="68.41,-92.43 72.90,-94.63"/>
    <junction id="j9" type="dead_end" x="148.66" y="-68.69" incLanes="e5r_0 e5r_1" intLanes="" shape="148.66,-68.69 152.09,-59.40 145.60,-76.97"/>

    <connection from="e0" to="e2r" fromLane="0" toLane="0" speed="4.68" via=":j3_2_0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="1" toLane="0" speed="4.92" via=":j3_3_0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="2" toLane="1" speed="12.60" via=":j3_3_1" dir="s" state="M"/>
    <connection from="e1" to="e13r" fromLane="0" toLane="0" speed="5.70" via=":j0_3_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e1" to="e13r" fromLane="1" toLane="1" speed="6.57" via=":j0_3_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e13r" to="e3r" fromLane="0" toLane="0" speed="4.32" via=":j2_2_0" dir="r" state="M"/>
    <connection from="e13r" to="e17r" fromLane="0" toLane="0" speed="7.12" via=":j2_3_0" dir="s" state="M"/>
    <connection from="e13r" to="e17r" fromLane="1" toLane="1" speed="6.57" via=":j2_3_1" dir="s" state="M"/>
    <connection from="e17r" to="e6r" fromLane="0" toLane="0" speed="4.97" via=":j4_2_0" dir="r" state="M"/>
    <connection from="e17r" to="e21r" fromLane="0" toLane="0" speed="7.18" via=":j4_3_0" dir="s" state="M"/>
    <connection from="e17r" to="e21r" fromLane="1" toLane="1" speed="6.60" via=":j4_3_1" dir="s" state="M"/>
    <connection from="e1r" to="e0r" fromLane="0" toLane="1" speed="3.45" via=":j3_1_0" dir="s" state="M"/>
    <connection from="e21r" to="e8r" fromLane="0" toLane="0" speed="5.18" via=":j6_2_0" dir="r" state="M"/>
    <connection from="e21r" to="e25r" fromLane="0" toLane="0" speed="7.34" via=":j6_3_0" dir="s" state="M"/>
    <connection from="e21r" to="e25r" fromLane="1" toLane="1" speed="6.60" via=":j6_3_1" dir="s" state="M"/>
    <connection from="e25r" to="e1r" fromLane="0" toLane="0" speed="5.04" via=":j0_0_0" dir="r" state="M"/>
    <connection from="e25r" to="e13r" fromLane="0" toLane="0" speed="7.34" via=":j0_1_0" dir="s" state="M"/>
    <connection from="e25r" to="e13r" fromLane="1" toLane="1" speed="6.83" via=":j0_1_1" dir="s" state="M"/>
    <connection from="e3" to="e17r" fromLane="0" toLane="0" speed="4.78" via=":j2_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e3" to="e17r" fromLane="1" toLane="1" speed="6.01" via=":j2_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e4r" to="e5r" fromLane="0" toLane="0" speed="9.38" via=":j10_3_0" dir="s" state="M"/>
    <connection from="e5" to="e7r" fromLane="0" toLane="0" speed="6.96" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e5" to="e6" fromLane="1" toLane="0" via=":j10_1_0" dir="s" state="M"/>
    <connection from="e5" to="e6" fromLane="2" toLane="1" via=":j10_1_1" dir="s" state="M"/>
    <connection from="e6" to="e21r" fromLane="0" toLane="0" speed="5.67" via=":j4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e6" to="e21r" fromLane="1" toLane="1" speed="5.78" via=":j4_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e6r" to="e5r" fromLane="0" toLane="1" speed="4.41" via=":j10_4_0" dir="s" state="M"/>
    <connection from="e8" to="e25r" fromLane="0" toLane="0" speed="5.07" via=":j6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e8" to="e25r" fromLane="1" toLane="1" speed="6.02" via=":j6_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="e9r" to="e0r" fromLane="0" toLane="0" speed="4.17" via=":j3_0_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e1r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_1" to="e13r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_1" to="e13r" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j0_3" to="e13r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j0_3" to="e13r" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":j10_0" to="e7r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j10_3" to="e5r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_4" to="e5r" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j2_0" to="e17r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_0" to="e17r" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":j2_2" to="e3r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j2_3" to="e17r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_3" to="e17r" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j3_0" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_1" to="e0r" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j3_2" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_3" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_3" to="e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j4_0" to="e21r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j4_0" to="e21r" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":j4_2" to="e6r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j4_3" to="e21r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_3" to="e21r" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j6_0" to="e25r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j6_0" to="e25r" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":j6_2" to="e8r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j6_3" to="e25r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_3" to="e25r" fromLane="1" toLane="1" dir="s" state="M"/>

    <roundabout nodes="j0 j2 j4 j6" edges="e13r e17r e21r e25r"/>

</net>
