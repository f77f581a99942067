<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T19:36:44.990581+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rdb7.nod.xml"/>
        <edge-files value="rdb7.edg.xml"/>
        <connection-files value="rdb7.con.xml"/>
    </input>

    <output>
        <output-file value="rdb7.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-73.24,-662.26,486.54,531.77" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.82427183797095 +lon_0=11.37005705534225 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.75" shape="-3.62,25.91 -3.60,25.76"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.62" length="1.55" width="3.75" shape="-23.03,10.63 -24.55,10.95"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="82.52,-21.26,0.14 82.23,-21.18,0.14"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="81.26,-24.54,0.14 81.55,-24.62,0.14"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.98" length="30.40" width="3.75" shape="60.39,-14.56 59.92,-14.39 59.45,-14.22 58.99,-14.05 58.52,-13.87 58.05,-13.70 57.58,-13.53 57.12,-13.36 56.65,-13.19 56.18,-13.03 55.71,-12.87 55.23,-12.72 54.76,-12.57 54.28,-12.41 53.81,-12.26 53.34,-12.11 52.86,-11.95 52.39,-11.80 51.91,-11.65 51.44,-11.50 50.96,-11.34 50.49,-11.19 50.02,-11.03 49.54,-10.88 49.07,-10.72 48.60,-10.57 48.12,-10.41 47.65,-10.26 47.18,-10.10 46.70,-9.95 46.23,-9.79 45.76,-9.63 45.29,-9.47 44.81,-9.31 44.34,-9.15 43.87,-8.99 43.40,-8.83 42.93,-8.67 42.45,-8.51 41.98,-8.35 41.51,-8.19 41.04,-8.03 40.57,-7.87 40.10,-7.71 39.62,-7.55 39.15,-7.39 38.68,-7.24 38.20,-7.08 37.73,-6.92 37.26,-6.77 36.78,-6.62 36.31,-6.46 35.83,-6.31 35.36,-6.16 34.88,-6.01 34.41,-5.86 33.94,-5.71 33.46,-5.56 32.99,-5.41 32.51,-5.25 32.04,-5.10 31.56,-4.95"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.93" length="31.09" width="3.50" shape="29.39,-11.76 29.86,-11.71 30.33,-11.66 30.80,-11.62 31.26,-11.57 31.73,-11.53 32.20,-11.48 32.67,-11.43 33.14,-11.41 33.61,-11.40 34.08,-11.42 34.56,-11.46 35.03,-11.52 35.51,-11.59 36.00,-11.69 36.48,-11.79 36.96,-11.88 37.45,-11.96 37.94,-12.05 38.42,-12.13 38.91,-12.20 39.40,-12.28 39.89,-12.35 40.38,-12.42 40.87,-12.49 41.35,-12.56 41.84,-12.62 42.33,-12.69 42.82,-12.76 43.31,-12.83 43.80,-12.90 44.29,-12.97 44.78,-13.04 45.26,-13.12 45.75,-13.20 46.24,-13.27 46.73,-13.36 47.21,-13.44 47.70,-13.53 48.18,-13.61 48.67,-13.71 49.15,-13.80 49.63,-13.90 50.12,-14.01 50.60,-14.11 51.08,-14.22 51.56,-14.33 52.04,-14.44 52.52,-14.56 53.00,-14.68 53.48,-14.81 53.96,-14.93 54.43,-15.07 54.89,-15.22 55.33,-15.40 55.76,-15.60 56.18,-15.82 56.59,-16.06 56.98,-16.32 57.37,-16.58 57.77,-16.84 58.16,-17.10 58.55,-17.37 58.94,-17.63 59.33,-17.90"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.59" width="3.75" shape="3.36,29.67 3.27,30.16 3.19,30.65 3.10,31.14 3.02,31.63 2.93,32.11 2.85,32.60 2.77,33.09 2.68,33.58 2.60,34.07 2.52,34.55 2.43,35.04 2.35,35.53 2.26,36.01 2.17,36.50 2.09,36.99 2.00,37.47 1.90,37.96 1.81,38.45 1.72,38.93 1.62,39.42 1.53,39.90 1.43,40.39 1.34,40.87 1.24,41.36 1.15,41.84 1.05,42.33 0.95,42.82 0.86,43.30 0.76,43.79 0.66,44.27 0.57,44.76 0.47,45.24 0.38,45.73 0.28,46.21 0.18,46.70 0.09,47.18 -0.01,47.67 -0.10,48.15 -0.20,48.64 -0.29,49.12 -0.39,49.61 -0.48,50.10 -0.57,50.58 -0.67,51.07 -0.76,51.55 -0.85,52.04 -0.94,52.53 -1.04,53.01 -1.13,53.50 -1.22,53.98 -1.31,54.47 -1.40,54.96 -1.49,55.44 -1.58,55.93 -1.67,56.42 -1.76,56.90 -1.85,57.39 -1.94,57.88 -2.03,58.36 -2.12,58.85 -2.21,59.34 -2.30,59.82 -2.39,60.31 -2.48,60.79 -2.57,61.28 -2.66,61.77 -2.75,62.25 -2.83,62.74 -2.92,63.23 -3.01,63.71 -3.10,64.20 -3.19,64.69 -3.28,65.17 -3.37,65.66 -3.46,66.15 -3.55,66.63 -3.64,67.12 -3.73,67.61 -3.82,68.09 -3.91,68.58 -4.00,69.07 -4.09,69.56"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.71" length="40.62" width="3.75" shape="-7.83,68.87 -7.68,68.41 -7.50,67.95 -7.31,67.51 -7.10,67.08 -6.88,66.65 -6.64,66.23 -6.41,65.81 -6.18,65.39 -5.97,64.96 -5.76,64.54 -5.55,64.11 -5.36,63.68 -5.18,63.24 -5.02,62.80 -4.88,62.34 -4.76,61.87 -4.66,61.40 -4.59,60.91 -4.52,60.42 -4.45,59.93 -4.38,59.44 -4.32,58.96 -4.25,58.47 -4.19,57.98 -4.13,57.49 -4.07,57.00 -4.01,56.51 -3.95,56.02 -3.89,55.53 -3.84,55.04 -3.78,54.55 -3.73,54.05 -3.68,53.56 -3.63,53.07 -3.58,52.58 -3.53,52.09 -3.49,51.60 -3.44,51.11 -3.40,50.62 -3.36,50.12 -3.31,49.63 -3.27,49.14 -3.23,48.65 -3.19,48.16 -3.15,47.66 -3.11,47.17 -3.08,46.68 -3.04,46.19 -3.00,45.69 -2.96,45.20 -2.92,44.71 -2.89,44.22 -2.85,43.73 -2.81,43.23 -2.78,42.74 -2.74,42.25 -2.71,41.76 -2.67,41.26 -2.64,40.77 -2.61,40.28 -2.57,39.79 -2.54,39.29 -2.51,38.80 -2.48,38.31 -2.45,37.81 -2.43,37.32 -2.42,36.83 -2.44,36.35 -2.46,35.86 -2.50,35.38 -2.56,34.90 -2.63,34.42 -2.72,33.94 -2.82,33.47 -2.94,32.99 -3.07,32.52 -3.22,32.06 -3.37,31.59 -3.50,31.12 -3.62,30.64 -3.73,30.17 -3.82,29.69 -3.90,29.21"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.59" width="3.75" shape="-29.74,12.16 -30.22,12.27 -30.71,12.39 -31.19,12.50 -31.67,12.62 -32.15,12.73 -32.63,12.84 -33.11,12.96 -33.59,13.07 -34.07,13.18 -34.55,13.30 -35.03,13.41 -35.51,13.53 -35.99,13.64 -36.46,13.75 -36.94,13.87 -37.42,13.98 -37.90,14.10 -38.38,14.21 -38.86,14.33 -39.34,14.44 -39.82,14.56 -40.30,14.67 -40.78,14.79 -41.26,14.90 -41.74,15.02 -42.22,15.14 -42.69,15.25 -43.17,15.37 -43.65,15.49 -44.13,15.61 -44.61,15.72 -45.09,15.84 -45.57,15.96 -46.04,16.08 -46.52,16.20 -47.00,16.31 -47.48,16.43 -47.96,16.55 -48.44,16.67 -48.92,16.79 -49.39,16.90 -49.87,17.02 -50.35,17.14 -50.83,17.26 -51.31,17.38 -51.79,17.50 -52.26,17.62 -52.74,17.74 -53.22,17.86 -53.69,17.99 -54.17,18.12 -54.64,18.25 -55.12,18.39 -55.59,18.53 -56.06,18.67 -56.53,18.81 -57.01,18.96 -57.48,19.11 -57.95,19.27 -58.42,19.42"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.48" length="30.02" width="3.72" shape="-59.72,15.57 -59.24,15.40 -58.77,15.26 -58.30,15.12 -57.84,15.00 -57.37,14.90 -56.90,14.82 -56.43,14.75 -55.95,14.71 -55.48,14.69 -54.99,14.69 -54.51,14.70 -54.03,14.71 -53.55,14.71 -53.07,14.70 -52.59,14.68 -52.12,14.65 -51.65,14.60 -51.17,14.54 -50.71,14.46 -50.24,14.36 -49.77,14.24 -49.31,14.10 -48.84,13.95 -48.38,13.78 -47.92,13.61 -47.46,13.44 -47.00,13.28 -46.54,13.11 -46.08,12.94 -45.62,12.77 -45.16,12.60 -44.70,12.43 -44.24,12.26 -43.78,12.09 -43.32,11.92 -42.86,11.75 -42.40,11.57 -41.94,11.40 -41.48,11.23 -41.02,11.06 -40.56,10.89 -40.10,10.72 -39.64,10.54 -39.18,10.37 -38.72,10.20 -38.26,10.03 -37.80,9.86 -37.34,9.68 -36.90,9.49 -36.46,9.29 -36.04,9.07 -35.63,8.83 -35.23,8.57 -34.84,8.30 -34.46,8.01 -34.10,7.70 -33.73,7.40 -33.36,7.09 -33.00,6.78 -32.63,6.48 -32.26,6.18 -31.88,5.89"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.80" length="37.71" width="3.50" shape="10.95,-73.15 10.90,-72.66 10.85,-72.16 10.79,-71.67 10.73,-71.18 10.67,-70.69 10.59,-70.20 10.51,-69.72 10.40,-69.24 10.27,-68.77 10.13,-68.31 9.97,-67.85 9.79,-67.40 9.61,-66.95 9.44,-66.50 9.28,-66.05 9.12,-65.60 8.96,-65.14 8.81,-64.69 8.67,-64.24 8.54,-63.78 8.43,-63.31 8.35,-62.84 8.28,-62.35 8.23,-61.87 8.20,-61.37 8.18,-60.88 8.15,-60.38 8.12,-59.88 8.10,-59.39 8.07,-58.89 8.05,-58.40 8.02,-57.90 8.00,-57.41 7.97,-56.91 7.95,-56.42 7.93,-55.92 7.91,-55.42 7.88,-54.93 7.86,-54.43 7.84,-53.94 7.82,-53.44 7.80,-52.95 7.78,-52.45 7.76,-51.95 7.73,-51.46 7.71,-50.96 7.69,-50.47 7.67,-49.97 7.65,-49.48 7.63,-48.98 7.61,-48.48 7.59,-47.99 7.57,-47.49 7.54,-47.00 7.52,-46.50 7.50,-46.00 7.48,-45.51 7.46,-45.01 7.44,-44.52 7.42,-44.02 7.40,-43.53 7.37,-43.03 7.35,-42.53 7.33,-42.04 7.33,-41.55 7.35,-41.06 7.40,-40.59 7.47,-40.11 7.56,-39.65 7.67,-39.19 7.81,-38.74 7.95,-38.28 8.09,-37.83 8.23,-37.38 8.37,-36.93 8.51,-36.47 8.65,-36.02"/>
    </edge>
    <edge id=":j15_1" function="internal">
        <lane id=":j15_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.55" width="3.50" shape="2.22,-36.27 2.29,-36.76 2.37,-37.25 2.44,-37.74 2.52,-38.23 2.59,-38.72 2.67,-39.21 2.75,-39.69 2.83,-40.18 2.91,-40.67 3.00,-41.16 3.08,-41.64 3.16,-42.13 3.24,-42.62 3.33,-43.10 3.41,-43.59 3.49,-44.08 3.58,-44.56 3.66,-45.05 3.74,-45.54 3.83,-46.02 3.91,-46.51 3.99,-47.00 4.08,-47.48 4.16,-47.97 4.24,-48.46 4.33,-48.94 4.41,-49.43 4.49,-49.92 4.58,-50.40 4.66,-50.89 4.74,-51.38 4.82,-51.86 4.91,-52.35 4.99,-52.84 5.07,-53.33 5.15,-53.81 5.23,-54.30 5.30,-54.79 5.38,-55.28 5.46,-55.76 5.53,-56.25 5.60,-56.74 5.68,-57.23 5.75,-57.72 5.82,-58.21 5.89,-58.69 5.96,-59.18 6.02,-59.67 6.09,-60.16 6.16,-60.65 6.22,-61.14 6.28,-61.63 6.34,-62.12 6.40,-62.61 6.46,-63.10 6.52,-63.59 6.58,-64.08 6.64,-64.57 6.69,-65.06 6.74,-65.55 6.80,-66.04 6.85,-66.54 6.90,-67.03 6.95,-67.52 6.99,-68.01 7.04,-68.50 7.09,-68.99 7.13,-69.48 7.18,-69.98 7.22,-70.47 7.26,-70.96 7.30,-71.45 7.35,-71.95 7.39,-72.44 7.43,-72.94 7.47,-73.43"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.31" length="0.81" width="3.75" shape="28.71,-4.04 28.66,-4.02 28.60,-4.01 28.56,-3.99 28.52,-3.97 28.48,-3.96 28.44,-3.95 28.41,-3.93 28.38,-3.92 28.35,-3.91 28.32,-3.89 28.29,-3.88 28.26,-3.86 28.23,-3.85 28.20,-3.83 28.16,-3.82 28.12,-3.80 28.08,-3.78 28.03,-3.75 27.97,-3.73"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.68" length="2.88" width="3.70" shape="-27.62,4.45,0.14 -24.90,3.50"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.75" shape="4.26,24.91 4.25,24.93 4.25,24.95 4.24,24.97 4.24,24.98 4.23,25.00 4.23,25.01 4.22,25.02 4.22,25.03 4.22,25.05 4.21,25.06 4.21,25.07 4.21,25.08 4.20,25.09 4.20,25.11 4.20,25.12 4.20,25.14 4.19,25.15 4.19,25.17 4.18,25.20"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="6.54" width="3.75" shape="8.36,-28.98 8.33,-28.49 8.30,-28.05 8.28,-27.65 8.27,-27.29 8.26,-26.96 8.25,-26.66 8.25,-26.37 8.25,-26.10 8.26,-25.84 8.27,-25.58 8.29,-25.32 8.30,-25.05 8.33,-24.77 8.35,-24.46 8.38,-24.13 8.41,-23.77 8.45,-23.38 8.49,-22.94 8.53,-22.45"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.88" length="1.69" width="3.75" shape="1.14,-29.74 1.16,-29.86 1.18,-29.97 1.20,-30.07 1.23,-30.16 1.26,-30.24 1.29,-30.31 1.32,-30.38 1.35,-30.44 1.39,-30.51 1.42,-30.57 1.45,-30.63 1.49,-30.69 1.52,-30.76 1.55,-30.83 1.57,-30.91 1.60,-31.00 1.62,-31.10 1.64,-31.21 1.65,-31.33"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.43" length="9.52" width="3.75" shape="24.54,-2.05 23.93,-1.71 23.38,-1.40 22.87,-1.11 22.41,-0.85 22.00,-0.59 21.61,-0.34 21.27,-0.10 20.95,0.15 20.65,0.41 20.38,0.68 20.12,0.97 19.88,1.28 19.65,1.63 19.43,2.01 19.20,2.44 18.98,2.91 18.75,3.43 18.51,4.01 18.25,4.65"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="5.02" length="6.75" width="3.75" shape="19.19,-1.98 19.22,-1.50 19.23,-1.01 19.23,-0.53 19.21,-0.04 19.18,0.44 19.13,0.92 19.07,1.40 19.00,1.87 18.91,2.35 18.80,2.81 18.69,3.28 18.55,3.74 18.41,4.20 18.25,4.65"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.79" length="9.99" width="3.75" shape="11.19,13.68 10.59,14.09 10.05,14.48 9.57,14.84 9.15,15.19 8.78,15.52 8.45,15.84 8.16,16.16 7.90,16.48 7.67,16.81 7.45,17.15 7.25,17.51 7.06,17.89 6.87,18.29 6.68,18.73 6.48,19.20 6.26,19.72 6.03,20.28 5.77,20.90 5.47,21.57"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="5.09" length="7.57" width="3.75" shape="11.19,13.68 10.80,13.93 10.40,14.18 10.00,14.41 9.58,14.63 9.16,14.84 8.74,15.04 8.30,15.22 7.86,15.40 7.42,15.56 6.97,15.71 6.51,15.84 6.05,15.96 5.59,16.07 5.12,16.17 4.65,16.25 4.17,16.32"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="6.74" length="13.09" width="3.75" shape="3.97,16.31 3.49,16.34 3.01,16.35 2.53,16.35 2.05,16.33 1.57,16.30 1.09,16.26 0.61,16.20 0.13,16.13 -0.34,16.05 -0.82,15.95 -1.29,15.84 -1.75,15.71 -2.22,15.57 -2.68,15.42 -3.13,15.25 -3.59,15.08 -4.03,14.88 -4.47,14.68 -4.91,14.46 -5.34,14.23 -5.76,13.99 -6.18,13.73 -6.58,13.47 -6.99,13.19 -7.38,12.90 -7.76,12.59 -8.14,12.28"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.59" length="10.22" width="3.75" shape="-3.89,21.20 -4.01,20.46 -4.12,19.79 -4.22,19.18 -4.32,18.61 -4.42,18.09 -4.52,17.62 -4.62,17.17 -4.75,16.75 -4.88,16.36 -5.04,15.98 -5.23,15.61 -5.44,15.24 -5.69,14.87 -5.98,14.49 -6.31,14.10 -6.68,13.69 -7.11,13.25 -7.60,12.79 -8.14,12.28"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.99" length="9.60" width="3.75" shape="-8.31,12.12 -8.83,11.67 -9.31,11.28 -9.76,10.94 -10.18,10.67 -10.59,10.44 -10.98,10.26 -11.37,10.12 -11.75,10.02 -12.14,9.95 -12.53,9.91 -12.93,9.89 -13.35,9.90 -13.80,9.91 -14.27,9.94 -14.78,9.97 -15.33,10.00 -15.92,10.03 -16.56,10.05 -17.26,10.06"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="7.06" length="9.10" width="3.75" shape="-8.31,12.12 -8.67,11.80 -9.01,11.48 -9.35,11.14 -9.68,10.80 -10.00,10.44 -10.31,10.08 -10.61,9.70 -10.90,9.32 -11.18,8.93 -11.45,8.53 -11.70,8.13 -11.95,7.71 -12.19,7.29 -12.41,6.87 -12.62,6.43 -12.82,5.99 -13.01,5.55 -13.18,5.09 -13.34,4.64 -13.49,4.18 -13.65,3.63"/>
        <lane id=":ring3_1_1" index="1" speed="4.98" length="9.10" width="3.75" shape="-5.73,9.40 -6.08,9.10 -6.43,8.79 -6.76,8.46 -7.08,8.12 -7.39,7.77 -7.69,7.41 -7.98,7.04 -8.25,6.66 -8.51,6.26 -8.76,5.86 -8.99,5.45 -9.21,5.03 -9.42,4.60 -9.61,4.16 -9.79,3.72 -9.95,3.27 -10.09,2.81"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.89" length="8.73" width="3.75" shape="-19.15,0.48 -18.63,0.11 -18.15,-0.21 -17.69,-0.50 -17.27,-0.76 -16.87,-0.99 -16.50,-1.22 -16.15,-1.43 -15.83,-1.64 -15.53,-1.86 -15.25,-2.08 -14.99,-2.32 -14.75,-2.59 -14.52,-2.88 -14.31,-3.21 -14.11,-3.59 -13.92,-4.01 -13.75,-4.48 -13.58,-5.02 -13.41,-5.63"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="6.44" length="8.47" width="3.75" shape="-13.65,3.66 -13.77,3.13 -13.87,2.65 -13.95,2.17 -14.02,1.68 -14.08,1.19 -14.12,0.70 -14.15,0.21 -14.16,-0.28 -14.16,-0.77 -14.15,-1.27 -14.12,-1.76 -14.08,-2.25 -14.03,-2.74 -13.96,-3.23 -13.88,-3.71 -13.78,-4.20 -13.67,-4.68 -13.55,-5.16 -13.41,-5.63"/>
        <lane id=":ring4_1_1" index="1" speed="6.09" length="8.47" width="3.75" shape="-10.12,2.61 -10.21,2.15 -10.29,1.68 -10.36,1.22 -10.40,0.75 -10.43,0.28 -10.45,-0.19 -10.45,-0.66 -10.43,-1.13 -10.39,-1.60 -10.34,-2.07 -10.28,-2.54 -10.20,-3.00 -10.10,-3.46 -9.98,-3.92 -9.85,-4.37 -9.71,-4.82"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.75" length="9.68" width="3.75" shape="-6.16,-14.70 -5.56,-15.08 -5.02,-15.44 -4.55,-15.77 -4.12,-16.08 -3.73,-16.38 -3.39,-16.67 -3.08,-16.96 -2.80,-17.26 -2.55,-17.56 -2.32,-17.87 -2.10,-18.20 -1.89,-18.55 -1.69,-18.93 -1.49,-19.34 -1.28,-19.79 -1.06,-20.28 -0.82,-20.82 -0.57,-21.42 -0.29,-22.07"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="4.71" length="11.44" width="3.75" shape="-4.59,-11.25 -4.31,-11.57 -4.02,-11.88 -3.72,-12.18 -3.40,-12.47 -3.08,-12.76 -2.74,-13.04 -2.39,-13.31 -2.04,-13.57 -1.67,-13.82 -1.29,-14.06 -0.90,-14.28 -0.50,-14.50 -0.09,-14.71 0.33,-14.90 0.75,-15.08 1.19,-15.25 1.63,-15.41 2.08,-15.55 2.54,-15.68 3.00,-15.80 3.47,-15.90 3.95,-15.99 4.43,-16.06 4.92,-16.12 5.41,-16.16"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.45" length="9.33" width="3.75" shape="8.69,-21.04 8.80,-20.37 8.91,-19.76 9.02,-19.22 9.13,-18.72 9.25,-18.26 9.39,-17.85 9.53,-17.47 9.69,-17.11 9.87,-16.78 10.07,-16.46 10.29,-16.15 10.54,-15.84 10.81,-15.53 11.12,-15.20 11.46,-14.86 11.83,-14.50 12.24,-14.11 12.70,-13.69 13.19,-13.23"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="5.28" length="8.22" width="3.75" shape="5.60,-16.13 6.08,-16.07 6.55,-16.00 7.02,-15.91 7.49,-15.81 7.96,-15.69 8.42,-15.56 8.88,-15.42 9.34,-15.26 9.79,-15.09 10.23,-14.90 10.68,-14.70 11.11,-14.49 11.54,-14.26 11.96,-14.02 12.38,-13.77 12.79,-13.51 13.19,-13.23"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.06" length="9.63" width="3.75" shape="13.34,-13.09 13.85,-12.63 14.33,-12.22 14.78,-11.88 15.20,-11.59 15.61,-11.35 16.00,-11.16 16.38,-11.00 16.76,-10.89 17.14,-10.80 17.53,-10.75 17.94,-10.71 18.36,-10.70 18.80,-10.70 19.28,-10.72 19.79,-10.74 20.33,-10.76 20.93,-10.79 21.57,-10.80 22.27,-10.81"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="6.83" length="12.68" width="3.75" shape="13.34,-13.09 13.71,-12.77 14.08,-12.44 14.43,-12.10 14.78,-11.75 15.11,-11.39 15.43,-11.02 15.74,-10.64 16.04,-10.25 16.32,-9.86 16.60,-9.45 16.86,-9.04 17.11,-8.62 17.34,-8.19 17.56,-7.76 17.77,-7.31 17.97,-6.87 18.15,-6.42 18.31,-5.96 18.47,-5.50 18.61,-5.03 18.73,-4.56 18.84,-4.09 18.94,-3.62 19.02,-3.14 19.09,-2.66 19.14,-2.18"/>
    </edge>

    <edge id="e11r" from="ring5" to="j7" priority="1" spreadType="center" shape="-1.84,-16.74 -1.81,-17.22 -1.75,-17.69 -1.68,-18.15 -1.58,-18.61 -1.46,-19.07 -1.32,-19.52 -1.17,-19.98 -1.00,-20.42 -0.81,-20.87 -0.62,-21.32 -0.41,-21.77 -0.22,-22.22 -0.05,-22.68 0.10,-23.15 0.24,-23.62 0.36,-24.09 0.47,-24.57 0.57,-25.06 0.65,-25.54 0.73,-26.03 0.79,-26.53 0.85,-27.02 0.90,-27.51 0.96,-28.01 1.01,-28.50 1.06,-29.00 1.11,-29.49 1.16,-29.98 1.21,-30.48">
        <lane id="e11r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.83" width="3.75" customShape="1" shape="-0.29,-22.07 -0.22,-22.22 -0.05,-22.68 0.10,-23.15 0.24,-23.62 0.36,-24.09 0.47,-24.57 0.57,-25.06 0.65,-25.54 0.73,-26.03 0.79,-26.53 0.85,-27.02 0.90,-27.51 0.96,-28.01 1.01,-28.50 1.06,-29.00 1.11,-29.49 1.14,-29.74"/>
    </edge>
    <edge id="e12" from="ring7" to="j12" priority="1" spreadType="center" shape="16.11,-10.04 16.56,-10.20 17.00,-10.35 17.45,-10.47 17.91,-10.58 18.36,-10.67 18.82,-10.74 19.29,-10.80 19.75,-10.84 20.22,-10.87 20.70,-10.87 21.17,-10.84 21.65,-10.82 22.13,-10.81 22.61,-10.81 23.08,-10.83 23.56,-10.85 24.04,-10.88 24.51,-10.92 24.99,-10.96 25.46,-11.01 25.93,-11.07 26.41,-11.13 26.88,-11.22 27.35,-11.31 27.83,-11.41 28.31,-11.52 28.78,-11.62 29.26,-11.73">
        <lane id="e12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.21" width="3.75" customShape="1" shape="22.27,-10.81 22.61,-10.81 23.08,-10.83 23.56,-10.85 24.04,-10.88 24.51,-10.92 24.99,-10.96 25.46,-11.01 25.93,-11.07 26.41,-11.13 26.88,-11.22 27.35,-11.31 27.83,-11.41 28.31,-11.52 28.78,-11.62 29.39,-11.76"/>
    </edge>
    <edge id="e15r" from="j14" to="j3" priority="1" shape="-31.28,7.65,0.14 -30.34,7.33,0.14 -26.35,5.99,0.14">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.50" width="3.72" shape="-31.88,5.89,0.14 -30.93,5.57,0.14 -27.62,4.45,0.14"/>
    </edge>
    <edge id="e16" from="j13" to="j8" priority="1" shape="-6.06,69.20,0.15 -7.01,74.36,0.15 -7.18,75.35,0.15 -7.36,76.33,0.15 -7.53,77.32,0.15 -7.70,78.30,0.15 -7.86,79.29,0.15 -8.03,80.28,0.15 -8.19,81.26,0.15 -8.34,82.25,0.15 -8.49,83.24,0.15 -8.64,84.23,0.15 -8.79,85.22,0.15 -8.94,86.21,0.15 -9.08,87.20,0.15 -9.98,93.72,0.15 -10.12,94.71,0.15 -72.75,531.77,0.15">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.28" width="3.75" customShape="1" shape="-4.09,69.56 -5.04,74.72 -5.21,75.70 -5.39,76.68 -5.56,77.66 -5.73,78.63 -5.89,79.62 -6.06,80.61 -6.21,81.57 -6.36,82.55 -6.51,83.54 -6.66,84.53 -6.81,85.52 -6.96,86.50 -7.10,87.47 -8.00,93.99 -8.14,94.99 -70.77,532.05"/>
    </edge>
    <edge id="e16r" from="j8" to="j13" priority="1" shape="-72.75,531.77,0.15 -10.12,94.71,0.15 -9.98,93.72,0.15 -9.08,87.20,0.15 -8.94,86.21,0.15 -8.79,85.22,0.15 -8.64,84.23,0.15 -8.49,83.24,0.15 -8.34,82.25,0.15 -8.19,81.26,0.15 -8.03,80.28,0.15 -7.86,79.29,0.15 -7.70,78.30,0.15 -7.53,77.32,0.15 -7.36,76.33,0.15 -7.18,75.35,0.15 -7.01,74.36,0.15 -6.06,69.20,0.15">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="467.43" width="3.59" shape="-74.53,531.52,0.15 -11.90,94.46,0.15 -11.76,93.47,0.15 -10.86,86.95,0.15 -10.72,85.95,0.15 -10.56,84.95,0.15 -10.41,83.96,0.15 -10.26,82.97,0.15 -10.11,81.98,0.15 -9.96,80.98,0.15 -9.80,79.98,0.15 -9.63,78.99,0.15 -9.47,78.00,0.15 -9.30,77.01,0.15 -9.13,76.02,0.15 -8.95,75.04,0.15 -8.78,74.04,0.15 -7.82,68.87,0.15"/>
    </edge>
    <edge id="e17" from="j12" to="j10" priority="1" shape="59.86,-16.23,0.14 61.93,-16.89,0.14 63.84,-17.49,0.14 64.79,-17.78,0.14 66.23,-18.23,0.14 72.98,-20.28,0.14 74.89,-20.86,0.14 75.85,-21.14,0.14 77.77,-21.71,0.14 78.73,-21.99,0.14 81.89,-22.90,0.14">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.92" width="3.50" shape="59.33,-17.90,0.14 61.40,-18.56,0.14 63.32,-19.16,0.14 64.27,-19.45,0.14 65.72,-19.90,0.14 72.47,-21.95,0.14 74.39,-22.54,0.14 75.35,-22.82,0.14 77.27,-23.39,0.14 78.24,-23.67,0.14 81.26,-24.54,0.14"/>
    </edge>
    <edge id="e17r" from="j10" to="j12" priority="1" shape="81.89,-22.90,0.14 78.73,-21.99,0.14 77.77,-21.71,0.14 75.85,-21.14,0.14 74.89,-20.86,0.14 72.98,-20.28,0.14 66.23,-18.23,0.14 64.79,-17.78,0.14 63.84,-17.49,0.14 61.93,-16.89,0.14 59.86,-16.23,0.14">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.82" width="3.50" shape="82.23,-21.18,0.14 79.22,-20.31,0.14 78.27,-20.03,0.14 76.35,-19.46,0.14 75.39,-19.18,0.14 73.49,-18.61,0.14 66.74,-16.56,0.14 65.31,-16.11,0.14 64.36,-15.82,0.14 62.46,-15.22,0.14 60.39,-14.56,0.14"/>
    </edge>
    <edge id="e18_0" from="j5" to="j13" priority="1" shape="1.37,28.95,0.15 1.24,29.66,0.15">
        <lane id="e18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.55" width="3.75" customShape="1" shape="4.18,25.20 3.36,29.67"/>
    </edge>
    <edge id="e18_1" from="ring1" to="j5" priority="1" spreadType="center" shape="7.18,15.51 7.18,15.98 7.15,16.44 7.10,16.90 7.03,17.35 6.94,17.80 6.83,18.25 6.70,18.69 6.55,19.13 6.39,19.57 6.21,20.01 6.01,20.44 5.80,20.87 5.59,21.31 5.40,21.74 5.21,22.18 5.04,22.63 4.87,23.08 4.71,23.53 4.56,23.99 4.41,24.45 4.26,24.91">
        <lane id="e18_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.55" width="3.75" customShape="1" shape="5.47,21.57 5.40,21.74 5.21,22.18 5.04,22.63 4.87,23.08 4.71,23.53 4.56,23.99 4.41,24.45 4.26,24.91"/>
    </edge>
    <edge id="e20" from="j6" to="ring6" priority="1" spreadType="center" shape="8.53,-22.45 8.57,-21.98 8.62,-21.51 8.68,-21.05 8.73,-20.59 8.77,-20.13 8.80,-19.68 8.81,-19.23 8.82,-18.78 8.81,-18.33 8.79,-17.88 8.76,-17.43 8.71,-16.98 8.64,-16.53 8.56,-16.07">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.42" width="3.75" customShape="1" shape="8.53,-22.45 8.57,-21.98 8.62,-21.51 8.69,-21.04"/>
    </edge>
    <edge id="e21r" from="j13" to="j0" priority="1" shape="-1.90,29.34,0.15 -1.84,28.39,0.15 -1.80,27.89,0.15 -1.76,27.39,0.15 -1.71,26.89,0.15 -1.63,26.11,0.15">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.31" width="3.75" customShape="1" shape="-3.90,29.21 -3.84,28.25 -3.79,27.73 -3.75,27.21 -3.70,26.69 -3.62,25.91"/>
    </edge>
    <edge id="e22" from="j15" to="j6" priority="1" shape="6.90,-36.09 6.79,-33.19 6.74,-31.75 6.72,-31.25 6.70,-30.75 6.68,-30.25 6.65,-29.75 6.62,-29.25 6.59,-28.76 6.56,-28.26 6.53,-27.76 6.49,-27.25 6.45,-26.76 6.41,-26.26 6.36,-25.76 6.31,-25.26 6.26,-24.77 6.20,-24.27 6.14,-23.77">
        <lane id="e22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.05" width="3.50" shape="8.65,-36.02 8.54,-33.13 8.49,-31.69 8.47,-31.18 8.45,-30.68 8.43,-30.16 8.40,-29.65 8.37,-29.14 8.36,-28.98"/>
    </edge>
    <edge id="e24" from="j7" to="j15" priority="1" shape="3.86,-31.72 3.94,-32.48 3.99,-32.98 4.05,-33.47 4.11,-33.97 4.28,-35.29 4.41,-36.28">
        <lane id="e24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.97" width="3.75" customShape="1" shape="1.65,-31.33 1.83,-33.22 1.90,-33.73 1.96,-34.24 2.13,-35.57 2.22,-36.27"/>
    </edge>
    <edge id="e25" from="ring3" to="j1" priority="1" spreadType="center" shape="-11.34,9.15 -11.79,9.32 -12.24,9.48 -12.69,9.61 -13.15,9.73 -13.61,9.83 -14.07,9.92 -14.54,9.99 -15.02,10.04 -15.50,10.08 -15.97,10.08 -16.46,10.07 -16.94,10.06 -17.42,10.06 -17.91,10.07 -18.39,10.09 -18.87,10.11 -19.35,10.14 -19.84,10.18 -20.32,10.22 -20.79,10.27 -21.27,10.33 -21.75,10.39 -22.24,10.47 -22.72,10.57 -23.20,10.66 -23.69,10.75">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.81" width="3.75" customShape="1" shape="-17.26,10.06 -17.42,10.06 -17.91,10.07 -18.39,10.09 -18.87,10.11 -19.35,10.14 -19.84,10.18 -20.32,10.22 -20.79,10.27 -21.27,10.33 -21.75,10.39 -22.24,10.47 -22.72,10.57 -23.03,10.63"/>
    </edge>
    <edge id="e27" from="j9" to="j10" priority="1" shape="486.54,-134.56,0.14 116.19,-32.64,0.14 115.22,-32.37,0.14 113.78,-31.97,0.14 93.73,-26.31,0.14 92.76,-26.04,0.14 91.80,-25.76,0.14 81.89,-22.90,0.14">
        <lane id="e27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.60" width="3.50" shape="487.00,-132.87,0.14 116.65,-30.95,0.14 115.69,-30.68,0.14 114.25,-30.29,0.14 94.21,-24.63,0.14 93.24,-24.36,0.14 92.29,-24.08,0.14 82.52,-21.26,0.14"/>
    </edge>
    <edge id="e27r" from="j10" to="j9" priority="1" shape="81.89,-22.90,0.14 91.80,-25.76,0.14 92.76,-26.04,0.14 93.73,-26.31,0.14 113.78,-31.97,0.14 115.22,-32.37,0.14 116.19,-32.64,0.14 486.54,-134.56,0.14">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="419.65" width="3.50" shape="81.55,-24.62,0.14 91.31,-27.44,0.14 92.28,-27.72,0.14 93.25,-27.99,0.14 113.31,-33.65,0.14 114.75,-34.06,0.14 115.72,-34.33,0.14 486.08,-136.25,0.14"/>
    </edge>
    <edge id="e28" from="j14" to="j11" priority="1" shape="-59.15,17.22,0.14 -60.05,17.52,0.14 -61.00,17.84,0.14 -61.95,18.16,0.14 -62.89,18.48,0.14 -63.84,18.81,0.14 -65.26,19.30,0.14 -66.20,19.64,0.14 -67.61,20.14,0.14 -69.02,20.65,0.14 -69.96,20.99,0.14 -70.90,21.34,0.14 -71.84,21.68,0.14 -73.24,22.21,0.14">
        <lane id="e28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.85" width="3.75" customShape="1" shape="-58.42,19.42 -59.31,19.72 -60.26,20.03 -61.21,20.35 -62.14,20.67 -63.08,21.00 -64.49,21.48 -65.42,21.82 -66.83,22.32 -68.23,22.83 -69.16,23.16 -70.10,23.51 -71.03,23.85 -72.42,24.38"/>
    </edge>
    <edge id="e28r" from="j11" to="j14" priority="1" shape="-73.24,22.21,0.14 -71.84,21.68,0.14 -70.90,21.34,0.14 -69.96,20.99,0.14 -69.02,20.65,0.14 -67.61,20.14,0.14 -66.20,19.64,0.14 -65.26,19.30,0.14 -63.84,18.81,0.14 -62.89,18.48,0.14 -61.95,18.16,0.14 -61.00,17.84,0.14 -60.05,17.52,0.14 -59.15,17.22,0.14">
        <lane id="e28r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.02" width="3.50" shape="-73.86,20.57,0.14 -72.45,20.04,0.14 -71.50,19.70,0.14 -70.56,19.35,0.14 -69.62,19.00,0.14 -68.20,18.49,0.14 -66.79,17.99,0.14 -65.84,17.65,0.14 -64.41,17.16,0.14 -63.46,16.83,0.14 -62.51,16.50,0.14 -61.56,16.18,0.14 -60.61,15.86,0.14 -59.70,15.56,0.14"/>
    </edge>
    <edge id="e3r" from="j0" to="ring2" priority="1" spreadType="center" shape="-3.60,25.76 -3.57,25.27 -3.57,24.80 -3.58,24.32 -3.59,23.85 -3.62,23.37 -3.66,22.90 -3.71,22.43 -3.77,21.96 -3.84,21.49 -3.92,21.02 -4.02,20.56 -4.12,20.09 -4.22,19.63 -4.31,19.16 -4.36,18.69 -4.40,18.22 -4.42,17.75 -4.42,17.28 -4.40,16.81 -4.37,16.34 -4.31,15.87 -4.23,15.40 -4.14,14.93">
        <lane id="e3r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.58" width="3.75" customShape="1" shape="-3.60,25.76 -3.57,25.27 -3.57,24.80 -3.58,24.32 -3.59,23.85 -3.62,23.37 -3.66,22.90 -3.71,22.43 -3.77,21.96 -3.84,21.49 -3.89,21.20"/>
    </edge>
    <edge id="e4" from="j1" to="j14" priority="1" shape="-25.70,8.90,0.14 -30.57,10.04,0.14">
        <lane id="e4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.33" width="3.75" customShape="1" shape="-24.55,10.95 -29.74,12.16"/>
    </edge>
    <edge id="e5r_0" from="j12" to="j2" priority="1" shape="30.94,-6.89,0.14 29.78,-6.52,0.14">
        <lane id="e5r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="3.75" customShape="1" shape="31.56,-4.95 28.71,-4.04"/>
    </edge>
    <edge id="e5r_1" from="j2" to="ring0" priority="1" spreadType="center" shape="27.97,-3.73 27.53,-3.54 27.09,-3.34 26.65,-3.14 26.22,-2.94 25.79,-2.73 25.37,-2.51 24.95,-2.28 24.54,-2.05 24.13,-1.80 23.74,-1.53 23.34,-1.26 22.94,-1.01 22.53,-0.79 22.12,-0.57 21.70,-0.37 21.27,-0.19 20.84,-0.01 20.40,0.14 19.96,0.28 19.51,0.41 19.05,0.51">
        <lane id="e5r_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.83" width="3.75" customShape="1" shape="27.97,-3.73 27.53,-3.54 27.09,-3.34 26.65,-3.14 26.22,-2.94 25.79,-2.73 25.37,-2.51 24.95,-2.28 24.54,-2.05"/>
    </edge>
    <edge id="e7r" from="j3" to="ring4" priority="1" spreadType="center" shape="-25.56,3.76 -25.10,3.58 -24.64,3.41 -24.18,3.23 -23.73,3.04 -23.29,2.84 -22.85,2.63 -22.42,2.41 -21.99,2.19 -21.56,1.96 -21.13,1.73 -20.71,1.49 -20.30,1.24 -19.89,0.98 -19.48,0.71 -19.09,0.43 -18.70,0.14 -18.30,-0.13 -17.88,-0.37 -17.47,-0.60 -17.04,-0.81 -16.62,-1.01 -16.18,-1.19 -15.74,-1.36 -15.30,-1.50 -14.84,-1.63 -14.38,-1.74">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.51" width="3.70" shape="-24.90,3.50 -24.64,3.41 -24.18,3.23 -23.73,3.04 -23.29,2.84 -22.85,2.63 -22.42,2.41 -21.99,2.19 -21.56,1.96 -21.13,1.73 -20.71,1.49 -20.30,1.24 -19.89,0.98 -19.48,0.71 -19.15,0.48"/>
    </edge>
    <edge id="e9" from="j15" to="j4" priority="1" shape="9.21,-73.29,0.14 9.32,-74.65,0.14 9.88,-81.78,0.14 54.91,-662.26,0.14">
        <lane id="e9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.73" width="3.50" shape="7.47,-73.43,0.14 7.58,-74.79,0.14 8.14,-81.92,0.14 53.17,-662.40,0.14"/>
    </edge>
    <edge id="e9r" from="j4" to="j15" priority="1" shape="54.91,-662.26,0.14 9.88,-81.78,0.14 9.32,-74.65,0.14 9.21,-73.29,0.14">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="590.75" width="3.50" shape="56.65,-662.12,0.14 11.62,-81.64,0.14 11.06,-74.51,0.14 10.95,-73.15,0.14"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="19.05,0.51 18.80,2.53 18.31,4.50 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 10.90,13.87 9.09,14.80 7.18,15.51">
        <lane id="ring0_1_0" index="0" speed="8.33" length="11.70" width="3.75" customShape="1" shape="18.25,4.65 17.58,6.40 16.63,8.20 15.47,9.87 14.11,11.39 12.58,12.73 11.19,13.68"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="7.18,15.51 4.93,16.03 2.62,16.23 0.31,16.11 -1.96,15.67 -4.14,14.93">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="4.17,16.32 3.97,16.31"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-3.34,13.01 -5.17,12.09 -6.85,10.92 -8.35,9.54 -9.65,7.95">
        <lane id="ring2_3_0" index="0" speed="8.33" length="0.22" width="3.75" customShape="1" shape="-8.14,12.28 -8.31,12.12"/>
        <lane id="ring2_3_1" index="1" speed="8.33" length="0.22" width="3.75" customShape="1" shape="-5.58,9.53 -5.73,9.40"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-9.65,7.95 -10.70,6.23 -11.50,4.38 -12.04,2.43 -12.31,0.43 -12.30,-1.59">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.15" width="3.75" customShape="1" shape="-13.63,3.71 -13.66,3.61"/>
        <lane id="ring3_4_1" index="1" speed="8.33" length="0.15" width="3.75" customShape="1" shape="-10.09,2.81 -10.12,2.61"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-12.30,-1.59 -12.06,-3.40 -11.59,-5.17 -10.90,-6.86 -10.01,-8.46 -8.93,-9.93 -7.67,-11.25 -6.26,-12.41 -4.72,-13.39 -3.06,-14.17 -1.32,-14.73">
        <lane id="ring4_5_0" index="0" speed="8.33" length="10.12" width="3.75" customShape="1" shape="-13.41,-5.63 -13.38,-5.76 -12.60,-7.67 -11.59,-9.48 -10.37,-11.14 -8.95,-12.63 -7.36,-13.93 -6.16,-14.70"/>
        <lane id="ring4_5_1" index="1" speed="8.33" length="10.12" width="3.75" customShape="1" shape="-9.71,-4.82 -9.20,-6.05 -8.43,-7.44 -7.49,-8.72 -6.39,-9.87 -5.16,-10.89 -4.59,-11.25"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="-1.84,-16.74 0.24,-17.14 2.35,-17.27 4.47,-17.13 6.55,-16.73 8.56,-16.07">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="5.41,-16.16 5.60,-16.13"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="8.56,-16.07 10.76,-15.00 12.78,-13.61 14.58,-11.95 16.11,-10.04">
        <lane id="ring6_7_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="13.19,-13.23 13.34,-13.09"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="16.11,-10.04 17.26,-8.12 18.13,-6.08 18.73,-3.93 19.04,-1.72 19.05,0.51">
        <lane id="ring7_0_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="19.14,-2.18 19.19,-1.98"/>
    </edge>

    <junction id="j0" type="priority" x="-1.63" y="26.11" z="0.15" incLanes="e21r_0" intLanes=":j0_0_0" shape="-1.73,25.83,0.15 -5.47,25.61,0.15 -5.49,25.75,0.15 -1.76,26.13,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="-25.70" y="8.90" z="0.14" incLanes="e25_0" intLanes=":j1_0_0" shape="-22.67,12.47,0.14 -23.39,8.79,0.14 -24.98,9.12,0.14 -24.12,12.77,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="81.89" y="-22.90" z="0.14" incLanes="e27_0 e17_0" intLanes=":j10_0_0 :j10_1_0" shape="83.00,-19.58,0.14 81.06,-26.30,0.14 80.78,-26.22,0.14 82.71,-19.50,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j11" type="dead_end" x="-73.24" y="22.21" z="0.14" incLanes="e28_0" intLanes="" shape="-73.24,22.21,0.14 -74.48,18.94,0.14 -71.75,26.13,0.14"/>
    <junction id="j12" type="priority" x="45.00" y="-11.57" z="0.14" incLanes="e17r_0 e12_0" intLanes=":j12_0_0 :j12_1_0" shape="60.92,-12.90,0.14 58.80,-19.56,0.14 52.55,-17.74,0.14 47.86,-16.70,0.14 43.93,-16.10,0.14 39.97,-15.60,0.14 35.20,-14.86,0.14 28.81,-13.55,0.14 32.13,-3.16,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j13" type="priority" x="-2.42" y="49.27" z="0.15" incLanes="e18_0_0 e16r_0" intLanes=":j13_0_0 :j13_1_0" shape="5.25,29.78,0.15 -5.77,29.09,0.15 -6.24,37.53,0.15 -6.51,43.78,0.15 -6.80,48.93,0.15 -7.28,54.05,0.15 -8.15,60.23,0.15 -9.59,68.55,0.15 -2.25,69.90,0.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="-44.86" y="12.44" z="0.14" incLanes="e4_0 e28r_0" intLanes=":j14_0_0 :j14_1_0" shape="-29.14,13.94,0.14 -32.48,4.13,0.14 -60.28,13.91,0.14 -57.82,21.20,0.14 -51.83,19.25,0.14 -47.36,17.96,0.14 -43.62,17.06,0.14 -39.86,16.27,0.14 -35.29,15.32,0.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="6.81" y="-54.69" z="0.07" incLanes="e9r_0 e24_0" intLanes=":j15_0_0 :j15_1_0" shape="12.70,-73.01,0.07 5.72,-73.57,0.07 0.34,-36.34,0.07 10.40,-35.96,0.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="29.78" y="-6.52" z="0.14" incLanes="e5r_0_0" intLanes=":j2_0_0" shape="29.28,-2.25,0.14 28.14,-5.83,0.14 27.80,-5.71,0.14 27.68,-5.66,0.14 27.42,-5.54,0.14 27.23,-5.45,0.14 28.71,-2.01,0.14 28.92,-2.11,0.14 28.99,-2.14,0.14 29.07,-2.18,0.14 29.16,-2.21,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j3" type="priority" x="-26.35" y="5.99" z="0.14" incLanes="e15r_0" intLanes=":j3_0_0" shape="-24.22,5.23,0.14 -25.57,1.78,0.14 -28.21,2.69,0.14 -27.02,6.22,0.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j4" type="dead_end" x="54.91" y="-662.26" z="0.14" incLanes="e9_0" intLanes="" shape="54.91,-662.26,0.14 51.42,-662.53,0.14 54.91,-662.26,0.14"/>
    <junction id="j5" type="priority" x="1.37" y="28.95" z="0.15" incLanes="e18_1_0" intLanes=":j5_0_0" shape="6.04,25.49,0.15 2.48,24.33,0.15 2.42,24.52,0.15 2.40,24.59,0.15 2.38,24.66,0.15 2.34,24.86,0.15 6.03,25.54,0.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="6.14" y="-23.77" incLanes="e22_0" intLanes=":j6_0_0" shape="6.66,-22.29 10.40,-22.61 10.08,-25.69 10.03,-26.49 10.04,-27.46 10.10,-28.77 6.62,-29.19 6.47,-26.67 6.45,-25.77 6.47,-24.86 6.54,-23.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="3.86" y="-31.72" incLanes="e11r_0" intLanes=":j7_0_0" shape="3.52,-31.16 -0.22,-31.51 -0.36,-30.93 -0.56,-30.54 -0.66,-30.30 -0.72,-29.96 3.00,-29.52 3.16,-30.13 3.37,-30.54 3.46,-30.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="dead_end" x="-72.75" y="531.77" z="0.15" incLanes="e16_0" intLanes="" shape="-72.75,531.77,0.15 -68.91,532.32,0.15 -72.63,531.79,0.15"/>
    <junction id="j9" type="dead_end" x="486.54" y="-134.56" z="0.14" incLanes="e27r_0" intLanes="" shape="486.54,-134.56,0.14 485.61,-137.93,0.14 486.54,-134.56,0.14"/>
    <junction id="ring0" type="priority" x="19.05" y="0.51" incLanes="e5r_1_0 ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="25.61,-0.50 23.46,-3.59 22.07,-3.07 21.51,-3.15 21.06,-3.46 20.69,-3.99 20.43,-4.75 16.79,-3.84 17.45,-0.94 17.53,0.12 17.42,1.17 17.08,2.40 16.50,3.98 20.00,5.33 21.32,2.58 22.03,1.74 22.91,1.05 24.07,0.36">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="7.18" y="15.51" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="3.80,20.73 7.15,22.41 8.41,19.35 8.96,18.27 9.67,17.31 10.71,16.35 12.24,15.23 10.13,12.13 2.43,14.35 2.24,18.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-4.14" y="14.93" incLanes="ring1_2_0 e3r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="5.71,18.27 5.89,14.53 -4.87,7.66 -9.46,13.62 -5.73,21.59 -2.05,20.81">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-11.34" y="9.15" incLanes="ring2_3_0 ring2_3_1" intLanes=":ring3_0_0 :ring3_1_0 :ring3_1_1" shape="-8.96,14.02 -4.07,8.35 -8.28,2.23 -15.47,4.11 -17.19,8.19 -17.32,11.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-14.38" y="-1.74" incLanes="e7r_0 ring3_4_0 ring3_4_1" intLanes=":ring4_0_0 :ring4_1_0 :ring4_1_1" shape="-7.85,-4.41 -15.25,-6.03 -16.14,-3.87 -16.75,-3.25 -17.51,-2.74 -18.46,-2.19 -19.65,-1.45 -18.66,2.39 -17.28,1.90 -16.71,2.06 -16.22,2.48 -15.80,3.16 -15.47,4.11 -8.27,2.33 -8.67,-0.21 -8.73,-1.12 -8.64,-2.01 -8.36,-3.06">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="-1.84" y="-16.74" incLanes="ring4_5_0 ring4_5_1" intLanes=":ring5_0_0 :ring5_1_0" shape="6.75,-14.06 7.31,-17.77 1.43,-21.32 -2.01,-22.81 -3.25,-19.99 -3.80,-19.04 -4.50,-18.22 -5.50,-17.39 -6.94,-16.42 -3.81,-9.52">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="8.56" y="-16.07" incLanes="e20_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="12.29,-11.51 14.85,-14.25 10.53,-21.33 6.84,-20.76 4.30,-18.22 3.74,-14.52">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="16.11" y="-10.04" incLanes="ring6_7_0" intLanes=":ring7_0_0 :ring7_1_0" shape="17.90,0.59 21.54,-0.32 22.21,-8.94 22.32,-12.68 19.05,-12.60 17.86,-12.68 16.77,-12.99 15.62,-13.66 14.25,-14.81 11.69,-12.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e11r" to="e24" fromLane="0" toLane="0" speed="5.88" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e12" to="e17" fromLane="0" toLane="0" speed="4.93" shape="29.39,-11.76 29.86,-11.71 30.33,-11.66 30.80,-11.62 31.26,-11.57 31.73,-11.53 32.20,-11.48 32.67,-11.43 33.14,-11.41 33.61,-11.40 34.08,-11.42 34.56,-11.46 35.03,-11.52 35.51,-11.59 36.00,-11.69 36.48,-11.79 36.96,-11.88 37.45,-11.96 37.94,-12.05 38.42,-12.13 38.91,-12.20 39.40,-12.28 39.89,-12.35 40.38,-12.42 40.87,-12.49 41.35,-12.56 41.84,-12.62 42.33,-12.69 42.82,-12.76 43.31,-12.83 43.80,-12.90 44.29,-12.97 44.78,-13.04 45.26,-13.12 45.75,-13.20 46.24,-13.27 46.73,-13.36 47.21,-13.44 47.70,-13.53 48.18,-13.61 48.67,-13.71 49.15,-13.80 49.63,-13.90 50.12,-14.01 50.60,-14.11 51.08,-14.22 51.56,-14.33 52.04,-14.44 52.52,-14.56 53.00,-14.68 53.48,-14.81 53.96,-14.93 54.43,-15.07 54.89,-15.22 55.33,-15.40 55.76,-15.60 56.18,-15.82 56.59,-16.06 56.98,-16.32 57.37,-16.58 57.77,-16.84 58.16,-17.10 58.55,-17.37 58.94,-17.63 59.33,-17.90" via=":j12_1_0" dir="s" state="M"/>
    <connection from="e15r" to="e7r" fromLane="0" toLane="0" speed="12.68" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e21r" fromLane="0" toLane="0" speed="4.71" shape="-7.83,68.87 -7.68,68.41 -7.50,67.95 -7.31,67.51 -7.10,67.08 -6.88,66.65 -6.64,66.23 -6.41,65.81 -6.18,65.39 -5.97,64.96 -5.76,64.54 -5.55,64.11 -5.36,63.68 -5.18,63.24 -5.02,62.80 -4.88,62.34 -4.76,61.87 -4.66,61.40 -4.59,60.91 -4.52,60.42 -4.45,59.93 -4.38,59.44 -4.32,58.96 -4.25,58.47 -4.19,57.98 -4.13,57.49 -4.07,57.00 -4.01,56.51 -3.95,56.02 -3.89,55.53 -3.84,55.04 -3.78,54.55 -3.73,54.05 -3.68,53.56 -3.63,53.07 -3.58,52.58 -3.53,52.09 -3.49,51.60 -3.44,51.11 -3.40,50.62 -3.36,50.12 -3.31,49.63 -3.27,49.14 -3.23,48.65 -3.19,48.16 -3.15,47.66 -3.11,47.17 -3.08,46.68 -3.04,46.19 -3.00,45.69 -2.96,45.20 -2.92,44.71 -2.89,44.22 -2.85,43.73 -2.81,43.23 -2.78,42.74 -2.74,42.25 -2.71,41.76 -2.67,41.26 -2.64,40.77 -2.61,40.28 -2.57,39.79 -2.54,39.29 -2.51,38.80 -2.48,38.31 -2.45,37.81 -2.43,37.32 -2.42,36.83 -2.44,36.35 -2.46,35.86 -2.50,35.38 -2.56,34.90 -2.63,34.42 -2.72,33.94 -2.82,33.47 -2.94,32.99 -3.07,32.52 -3.22,32.06 -3.37,31.59 -3.50,31.12 -3.62,30.64 -3.73,30.17 -3.82,29.69 -3.90,29.21" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e17" to="e27r" fromLane="0" toLane="0" via=":j10_1_0" dir="s" state="M"/>
    <connection from="e17r" to="e5r_0" fromLane="0" toLane="0" speed="12.98" shape="60.39,-14.56 59.92,-14.39 59.45,-14.22 58.99,-14.05 58.52,-13.87 58.05,-13.70 57.58,-13.53 57.12,-13.36 56.65,-13.19 56.18,-13.03 55.71,-12.87 55.23,-12.72 54.76,-12.57 54.28,-12.41 53.81,-12.26 53.34,-12.11 52.86,-11.95 52.39,-11.80 51.91,-11.65 51.44,-11.50 50.96,-11.34 50.49,-11.19 50.02,-11.03 49.54,-10.88 49.07,-10.72 48.60,-10.57 48.12,-10.41 47.65,-10.26 47.18,-10.10 46.70,-9.95 46.23,-9.79 45.76,-9.63 45.29,-9.47 44.81,-9.31 44.34,-9.15 43.87,-8.99 43.40,-8.83 42.93,-8.67 42.45,-8.51 41.98,-8.35 41.51,-8.19 41.04,-8.03 40.57,-7.87 40.10,-7.71 39.62,-7.55 39.15,-7.39 38.68,-7.24 38.20,-7.08 37.73,-6.92 37.26,-6.77 36.78,-6.62 36.31,-6.46 35.83,-6.31 35.36,-6.16 34.88,-6.01 34.41,-5.86 33.94,-5.71 33.46,-5.56 32.99,-5.41 32.51,-5.25 32.04,-5.10 31.56,-4.95" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e18_0" to="e16" fromLane="0" toLane="0" shape="3.36,29.67 3.27,30.16 3.19,30.65 3.10,31.14 3.02,31.63 2.93,32.11 2.85,32.60 2.77,33.09 2.68,33.58 2.60,34.07 2.52,34.55 2.43,35.04 2.35,35.53 2.26,36.01 2.17,36.50 2.09,36.99 2.00,37.47 1.90,37.96 1.81,38.45 1.72,38.93 1.62,39.42 1.53,39.90 1.43,40.39 1.34,40.87 1.24,41.36 1.15,41.84 1.05,42.33 0.95,42.82 0.86,43.30 0.76,43.79 0.66,44.27 0.57,44.76 0.47,45.24 0.38,45.73 0.28,46.21 0.18,46.70 0.09,47.18 -0.01,47.67 -0.10,48.15 -0.20,48.64 -0.29,49.12 -0.39,49.61 -0.48,50.10 -0.57,50.58 -0.67,51.07 -0.76,51.55 -0.85,52.04 -0.94,52.53 -1.04,53.01 -1.13,53.50 -1.22,53.98 -1.31,54.47 -1.40,54.96 -1.49,55.44 -1.58,55.93 -1.67,56.42 -1.76,56.90 -1.85,57.39 -1.94,57.88 -2.03,58.36 -2.12,58.85 -2.21,59.34 -2.30,59.82 -2.39,60.31 -2.48,60.79 -2.57,61.28 -2.66,61.77 -2.75,62.25 -2.83,62.74 -2.92,63.23 -3.01,63.71 -3.10,64.20 -3.19,64.69 -3.28,65.17 -3.37,65.66 -3.46,66.15 -3.55,66.63 -3.64,67.12 -3.73,67.61 -3.82,68.09 -3.91,68.58 -4.00,69.07 -4.09,69.56" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e18_1" to="e18_0" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e20" to="ring6_7" fromLane="0" toLane="0" speed="4.45" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e21r" to="e3r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e22" to="e20" fromLane="0" toLane="0" speed="8.14" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e24" to="e9" fromLane="0" toLane="0" shape="2.22,-36.27 2.29,-36.76 2.37,-37.25 2.44,-37.74 2.52,-38.23 2.59,-38.72 2.67,-39.21 2.75,-39.69 2.83,-40.18 2.91,-40.67 3.00,-41.16 3.08,-41.64 3.16,-42.13 3.24,-42.62 3.33,-43.10 3.41,-43.59 3.49,-44.08 3.58,-44.56 3.66,-45.05 3.74,-45.54 3.83,-46.02 3.91,-46.51 3.99,-47.00 4.08,-47.48 4.16,-47.97 4.24,-48.46 4.33,-48.94 4.41,-49.43 4.49,-49.92 4.58,-50.40 4.66,-50.89 4.74,-51.38 4.82,-51.86 4.91,-52.35 4.99,-52.84 5.07,-53.33 5.15,-53.81 5.23,-54.30 5.30,-54.79 5.38,-55.28 5.46,-55.76 5.53,-56.25 5.60,-56.74 5.68,-57.23 5.75,-57.72 5.82,-58.21 5.89,-58.69 5.96,-59.18 6.02,-59.67 6.09,-60.16 6.16,-60.65 6.22,-61.14 6.28,-61.63 6.34,-62.12 6.40,-62.61 6.46,-63.10 6.52,-63.59 6.58,-64.08 6.64,-64.57 6.69,-65.06 6.74,-65.55 6.80,-66.04 6.85,-66.54 6.90,-67.03 6.95,-67.52 6.99,-68.01 7.04,-68.50 7.09,-68.99 7.13,-69.48 7.18,-69.98 7.22,-70.47 7.26,-70.96 7.30,-71.45 7.35,-71.95 7.39,-72.44 7.43,-72.94 7.47,-73.43" via=":j15_1_0" dir="s" state="M"/>
    <connection from="e25" to="e4" fromLane="0" toLane="0" speed="12.62" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e27" to="e17r" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e28r" to="e15r" fromLane="0" toLane="0" speed="4.48" shape="-59.70,15.56 -59.24,15.40 -58.77,15.26 -58.30,15.12 -57.84,15.00 -57.37,14.90 -56.90,14.82 -56.43,14.75 -55.95,14.71 -55.48,14.69 -54.99,14.69 -54.51,14.70 -54.03,14.71 -53.55,14.71 -53.07,14.70 -52.59,14.68 -52.12,14.65 -51.65,14.60 -51.17,14.54 -50.71,14.46 -50.24,14.36 -49.77,14.24 -49.31,14.10 -48.84,13.95 -48.38,13.78 -47.92,13.61 -47.46,13.44 -47.00,13.28 -46.54,13.11 -46.08,12.94 -45.62,12.77 -45.16,12.60 -44.70,12.43 -44.24,12.26 -43.78,12.09 -43.32,11.92 -42.86,11.75 -42.40,11.57 -41.94,11.40 -41.48,11.23 -41.02,11.06 -40.56,10.89 -40.10,10.72 -39.64,10.54 -39.18,10.37 -38.72,10.20 -38.26,10.03 -37.80,9.86 -37.34,9.68 -36.90,9.49 -36.46,9.29 -36.04,9.07 -35.63,8.83 -35.23,8.57 -34.84,8.30 -34.46,8.01 -34.10,7.70 -33.73,7.40 -33.36,7.09 -33.00,6.78 -32.63,6.48 -32.26,6.18 -31.88,5.89" via=":j14_1_0" dir="s" state="M"/>
    <connection from="e3r" to="ring2_3" fromLane="0" toLane="0" speed="4.59" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e4" to="e28" fromLane="0" toLane="0" shape="-29.74,12.16 -30.22,12.27 -30.71,12.39 -31.19,12.50 -31.67,12.62 -32.15,12.73 -32.63,12.84 -33.11,12.96 -33.59,13.07 -34.07,13.18 -34.55,13.30 -35.03,13.41 -35.51,13.53 -35.99,13.64 -36.46,13.75 -36.94,13.87 -37.42,13.98 -37.90,14.10 -38.38,14.21 -38.86,14.33 -39.34,14.44 -39.82,14.56 -40.30,14.67 -40.78,14.79 -41.26,14.90 -41.74,15.02 -42.22,15.14 -42.69,15.25 -43.17,15.37 -43.65,15.49 -44.13,15.61 -44.61,15.72 -45.09,15.84 -45.57,15.96 -46.04,16.08 -46.52,16.20 -47.00,16.31 -47.48,16.43 -47.96,16.55 -48.44,16.67 -48.92,16.79 -49.39,16.90 -49.87,17.02 -50.35,17.14 -50.83,17.26 -51.31,17.38 -51.79,17.50 -52.26,17.62 -52.74,17.74 -53.22,17.86 -53.69,17.99 -54.17,18.12 -54.64,18.25 -55.12,18.39 -55.59,18.53 -56.06,18.67 -56.53,18.81 -57.01,18.96 -57.48,19.11 -57.95,19.27 -58.42,19.42" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e5r_0" to="e5r_1" fromLane="0" toLane="0" speed="7.31" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e5r_1" to="ring0_1" fromLane="0" toLane="0" speed="4.43" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e7r" to="ring4_5" fromLane="0" toLane="0" speed="3.89" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e9r" to="e22" fromLane="0" toLane="0" speed="4.80" shape="10.95,-73.15 10.90,-72.66 10.85,-72.16 10.79,-71.67 10.73,-71.18 10.67,-70.69 10.59,-70.20 10.51,-69.72 10.40,-69.24 10.27,-68.77 10.13,-68.31 9.97,-67.85 9.79,-67.40 9.61,-66.95 9.44,-66.50 9.28,-66.05 9.12,-65.60 8.96,-65.14 8.81,-64.69 8.67,-64.24 8.54,-63.78 8.43,-63.31 8.35,-62.84 8.28,-62.35 8.23,-61.87 8.20,-61.37 8.18,-60.88 8.15,-60.38 8.12,-59.88 8.10,-59.39 8.07,-58.89 8.05,-58.40 8.02,-57.90 8.00,-57.41 7.97,-56.91 7.95,-56.42 7.93,-55.92 7.91,-55.42 7.88,-54.93 7.86,-54.43 7.84,-53.94 7.82,-53.44 7.80,-52.95 7.78,-52.45 7.76,-51.95 7.73,-51.46 7.71,-50.96 7.69,-50.47 7.67,-49.97 7.65,-49.48 7.63,-48.98 7.61,-48.48 7.59,-47.99 7.57,-47.49 7.54,-47.00 7.52,-46.50 7.50,-46.00 7.48,-45.51 7.46,-45.01 7.44,-44.52 7.42,-44.02 7.40,-43.53 7.37,-43.03 7.35,-42.53 7.33,-42.04 7.33,-41.55 7.35,-41.06 7.40,-40.59 7.47,-40.11 7.56,-39.65 7.67,-39.19 7.81,-38.74 7.95,-38.28 8.09,-37.83 8.23,-37.38 8.37,-36.93 8.51,-36.47 8.65,-36.02" via=":j15_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e18_1" fromLane="0" toLane="0" speed="4.79" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="5.09" shape="11.19,13.68 10.80,13.93 10.40,14.18 10.00,14.41 9.58,14.63 9.16,14.84 8.74,15.04 8.30,15.22 7.86,15.40 7.42,15.56 6.97,15.71 6.51,15.84 6.05,15.96 5.59,16.07 5.12,16.17 4.65,16.25 4.17,16.32" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="6.74" shape="3.97,16.31 3.49,16.34 3.01,16.35 2.53,16.35 2.05,16.33 1.57,16.30 1.09,16.26 0.61,16.20 0.13,16.13 -0.34,16.05 -0.82,15.95 -1.29,15.84 -1.75,15.71 -2.22,15.57 -2.68,15.42 -3.13,15.25 -3.59,15.08 -4.03,14.88 -4.47,14.68 -4.91,14.46 -5.34,14.23 -5.76,13.99 -6.18,13.73 -6.58,13.47 -6.99,13.19 -7.38,12.90 -7.76,12.59 -8.14,12.28" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e25" fromLane="0" toLane="0" speed="3.99" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="7.06" shape="-8.31,12.12 -8.67,11.80 -9.01,11.48 -9.35,11.14 -9.68,10.80 -10.00,10.44 -10.31,10.08 -10.61,9.70 -10.90,9.32 -11.18,8.93 -11.45,8.53 -11.70,8.13 -11.95,7.71 -12.19,7.29 -12.41,6.87 -12.62,6.43 -12.82,5.99 -13.01,5.55 -13.18,5.09 -13.34,4.64 -13.49,4.18 -13.63,3.71" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="1" toLane="1" speed="4.98" shape="-5.73,9.40 -6.08,9.10 -6.43,8.79 -6.76,8.46 -7.08,8.12 -7.39,7.77 -7.69,7.41 -7.98,7.04 -8.25,6.66 -8.51,6.26 -8.76,5.86 -8.99,5.45 -9.21,5.03 -9.42,4.60 -9.61,4.16 -9.79,3.72 -9.95,3.27 -10.09,2.81" via=":ring3_1_1" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="6.44" shape="-13.66,3.61 -13.77,3.13 -13.87,2.65 -13.95,2.17 -14.02,1.68 -14.08,1.19 -14.12,0.70 -14.15,0.21 -14.16,-0.28 -14.16,-0.77 -14.15,-1.27 -14.12,-1.76 -14.08,-2.25 -14.03,-2.74 -13.96,-3.23 -13.88,-3.71 -13.78,-4.20 -13.67,-4.68 -13.55,-5.16 -13.41,-5.63" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="1" toLane="1" speed="6.09" shape="-10.12,2.61 -10.21,2.15 -10.29,1.68 -10.36,1.22 -10.40,0.75 -10.43,0.28 -10.45,-0.19 -10.45,-0.66 -10.43,-1.13 -10.39,-1.60 -10.34,-2.07 -10.28,-2.54 -10.20,-3.00 -10.10,-3.46 -9.98,-3.92 -9.85,-4.37 -9.71,-4.82" via=":ring4_1_1" dir="s" state="M"/>
    <connection from="ring4_5" to="e11r" fromLane="0" toLane="0" speed="4.75" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="1" toLane="0" speed="4.71" shape="-4.59,-11.25 -4.31,-11.57 -4.02,-11.88 -3.72,-12.18 -3.40,-12.47 -3.08,-12.76 -2.74,-13.04 -2.39,-13.31 -2.04,-13.57 -1.67,-13.82 -1.29,-14.06 -0.90,-14.28 -0.50,-14.50 -0.09,-14.71 0.33,-14.90 0.75,-15.08 1.19,-15.25 1.63,-15.41 2.08,-15.55 2.54,-15.68 3.00,-15.80 3.47,-15.90 3.95,-15.99 4.43,-16.06 4.92,-16.12 5.41,-16.16" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" speed="5.28" shape="5.60,-16.13 6.08,-16.07 6.55,-16.00 7.02,-15.91 7.49,-15.81 7.96,-15.69 8.42,-15.56 8.88,-15.42 9.34,-15.26 9.79,-15.09 10.23,-14.90 10.68,-14.70 11.11,-14.49 11.54,-14.26 11.96,-14.02 12.38,-13.77 12.79,-13.51 13.19,-13.23" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_7" to="e12" fromLane="0" toLane="0" speed="4.06" via=":ring7_0_0" dir="r" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" speed="6.83" shape="13.34,-13.09 13.71,-12.77 14.08,-12.44 14.43,-12.10 14.78,-11.75 15.11,-11.39 15.43,-11.02 15.74,-10.64 16.04,-10.25 16.32,-9.86 16.60,-9.45 16.86,-9.04 17.11,-8.62 17.34,-8.19 17.56,-7.76 17.77,-7.31 17.97,-6.87 18.15,-6.42 18.31,-5.96 18.47,-5.50 18.61,-5.03 18.73,-4.56 18.84,-4.09 18.94,-3.62 19.02,-3.14 19.09,-2.66 19.14,-2.18" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" speed="5.02" shape="19.19,-1.98 19.22,-1.50 19.23,-1.01 19.23,-0.53 19.21,-0.04 19.18,0.44 19.13,0.92 19.07,1.40 19.00,1.87 18.91,2.35 18.80,2.81 18.69,3.28 18.55,3.74 18.41,4.20 18.25,4.65" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e3r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e17r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e5r_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_1" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_1" to="e21r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_1" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_1" to="e9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e5r_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_0" to="e7r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e18_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e18_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e25" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring5_0" to="e11r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring7_0" to="e12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring7_1" to="ring7_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0"/>

</net>
