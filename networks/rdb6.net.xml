<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:34.437835+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb6/rdb6.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb6/rdb6.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb6/rdb6.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb6.net.xml.7gkqnmkm.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-88.55,-228.17,220.92,123.42" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.79151402289521 +lon_0=11.37743667580125 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="3.60" shape="-30.49,22.85 -30.50,22.87"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="-11.48,-27.16 -11.53,-27.45"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="4.05" shape="5.98,26.91 6.00,27.06"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.29" width="3.50" shape="29.73,-11.80 29.52,-11.60"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.42" width="4.42" shape="17.33,-12.61 17.46,-13.01"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.94" width="4.13" shape="19.48,-13.89 20.27,-14.24 20.82,-14.49 21.35,-14.77 22.07,-15.25"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.80" width="3.69" shape="-0.74,29.02 -0.89,28.20 -1.00,27.64 -1.15,27.09 -1.41,26.30"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.21" width="5.33" shape="-0.25,-35.81 2.12,-33.64"/>
    </edge>
    <edge id=":j17_0" function="internal">
        <lane id=":j17_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.53" length="4.54" width="3.50" shape="-8.88,-19.96 -9.56,-20.49 -10.13,-21.31 -10.58,-22.44 -10.91,-23.87"/>
    </edge>
    <edge id=":j18_0" function="internal">
        <lane id=":j18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="3.83" shape="-31.47,14.68 -29.03,12.94"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.87" width="4.08" shape="-27.50,11.91 -25.20,10.20"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.84" width="3.94" shape="21.53,-5.95 20.85,-5.47 20.42,-5.09 20.02,-4.66 19.44,-4.05"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.50" shape="24.94,-8.18 24.69,-8.01"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="3.74" shape="-33.32,16.03 -33.09,15.85"/>
    </edge>
    <edge id=":j23_0" function="internal">
        <lane id=":j23_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.42" width="4.86" shape="-42.33,31.53 -43.19,32.52 -43.96,33.15 -45.12,34.09 -45.89,34.73 -46.66,35.36 -47.38,35.97 -48.53,36.93 -49.29,37.57 -50.04,38.21 -50.80,38.85 -51.93,39.83 -52.68,40.47 -53.43,41.13 -54.17,41.78 -55.29,42.76 -56.41,43.74 -57.15,44.40 -57.89,45.06 -58.26,45.39 -59.00,46.05 -60.11,47.04 -61.22,48.04 -61.96,48.70 -62.70,49.36 -63.43,50.02 -63.81,50.36 -64.20,50.70 -64.58,51.04 -64.97,51.37 -65.36,51.71 -65.75,52.04 -66.14,52.37 -66.53,52.69 -66.93,53.02 -67.32,53.34 -67.72,53.66 -68.12,53.98 -68.52,54.30 -68.93,54.62 -69.33,54.93 -69.74,55.24 -70.15,55.55 -70.40,55.74 -70.73,55.77"/>
    </edge>
    <edge id=":j23_1" function="internal">
        <lane id=":j23_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.87" width="3.74" shape="-73.26,52.43 -73.05,52.27 -72.87,52.14 -72.48,51.84 -72.09,51.53 -71.71,51.23 -71.32,50.92 -70.94,50.62 -70.56,50.31 -70.17,50.00 -69.79,49.68 -69.42,49.37 -69.04,49.05 -68.66,48.74 -68.29,48.42 -67.92,48.09 -67.55,47.77 -67.18,47.45 -66.81,47.12 -66.44,46.79 -65.22,45.69 -64.48,45.02 -63.75,44.35 -63.01,43.68 -62.28,43.00 -61.55,42.32 -60.82,41.64 -60.13,40.99 -59.77,40.65 -58.68,39.63 -57.96,38.94 -56.88,37.91 -55.81,36.87 -55.09,36.18 -54.38,35.48 -53.67,34.78 -52.96,34.09 -52.25,33.39 -51.19,32.33 -49.11,30.25 -48.39,29.54 -47.67,28.83 -47.31,28.48 -46.59,27.78 -46.23,27.39"/>
    </edge>
    <edge id=":j24_0" function="internal">
        <lane id=":j24_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.45" width="3.50" shape="53.68,-35.03 52.22,-33.51 51.84,-33.20 51.47,-32.89 51.09,-32.58 50.72,-32.26 50.36,-31.94 49.99,-31.62 49.62,-31.30 49.26,-30.97 48.90,-30.65 48.53,-30.32 48.17,-29.99 47.82,-29.66 47.46,-29.33 47.10,-28.99 46.75,-28.66 46.40,-28.32 46.05,-27.98 45.70,-27.64 43.69,-25.64 42.26,-24.23 41.18,-23.18 40.46,-22.47 38.17,-20.92 35.60,-20.48 34.90,-19.76 34.21,-19.04 33.49,-18.29 33.14,-17.93 32.79,-17.58 32.44,-17.22 32.09,-16.87 31.73,-16.52 31.11,-15.92 32.10,-14.89"/>
    </edge>
    <edge id=":j24_1" function="internal">
        <lane id=":j24_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.34" width="3.70" shape="22.26,-26.77 27.41,-28.14 34.46,-31.59 42.02,-36.22 48.72,-41.12"/>
    </edge>
    <edge id=":j24_2" function="internal">
        <lane id=":j24_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.89" length="21.12" width="3.50" shape="22.26,-26.77 28.51,-25.75 33.10,-22.97 34.84,-19.02 32.50,-14.48"/>
    </edge>
    <edge id=":j24_3" function="internal">
        <lane id=":j24_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.03" width="4.25" shape="26.52,-20.65 27.14,-21.08 27.94,-21.65 29.14,-22.54 29.93,-23.13 30.71,-23.73 31.49,-24.33 32.66,-25.25 34.50,-26.72 38.50,-29.96 39.66,-30.90 40.80,-31.85 41.95,-32.80 42.72,-33.43 43.48,-34.06 44.62,-35.02 45.39,-35.65 46.15,-36.28 49.92,-36.32 51.23,-38.04"/>
    </edge>
    <edge id=":j25_0" function="internal">
        <lane id=":j25_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.12" width="3.50" shape="-11.55,-27.56 -13.37,-29.30 -13.68,-31.21 -13.92,-32.70 -14.08,-33.70 -14.39,-35.69 -14.54,-36.69 -14.77,-38.18 -14.91,-39.17 -15.11,-40.50 -15.65,-44.23 -15.79,-45.21 -16.01,-46.68 -14.26,-48.46 -15.43,-52.72 -15.45,-52.82 -15.60,-53.80 -15.76,-54.80"/>
    </edge>
    <edge id=":j25_1" function="internal">
        <lane id=":j25_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.35" width="3.50" shape="-12.30,-55.38 -12.14,-54.35 -11.97,-53.26 -12.07,-50.66 -13.47,-49.93 -13.38,-49.43 -13.28,-48.94 -13.18,-48.44 -13.06,-47.95 -12.94,-47.46 -12.80,-46.98 -12.66,-46.49 -12.51,-46.01 -12.36,-45.53 -12.19,-45.06 -12.02,-44.58 -11.90,-44.27 -11.67,-43.69 -11.49,-43.23 -11.32,-42.76 -11.15,-42.30 -10.98,-41.83 -10.81,-41.36 -10.65,-40.89 -10.49,-40.41 -10.34,-39.94 -10.19,-39.46 -10.04,-38.99 -9.36,-36.71 -9.07,-35.75 -7.61,-30.86 -7.53,-30.58 -7.45,-30.32 -7.31,-29.85 -7.03,-28.89 -5.10,-29.40"/>
    </edge>
    <edge id=":j26_0" function="internal">
        <lane id=":j26_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="44.77" width="3.64" shape="12.13,93.97 11.78,91.90 11.43,89.83 10.76,85.88 10.59,84.90 10.24,82.93 10.07,81.96 9.80,80.48 9.53,79.01 9.34,78.04 9.06,76.57 8.78,75.10 8.49,73.63 8.10,71.68 7.90,70.70 7.60,69.24 7.39,68.26 7.08,66.80 6.87,65.83 3.47,50.06"/>
    </edge>
    <edge id=":j26_1" function="internal">
        <lane id=":j26_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="45.02" width="3.50" shape="9.19,48.83 11.56,67.68 11.69,68.67 11.96,70.65 12.24,72.62 12.38,73.60 12.67,75.58 12.97,77.55 13.27,79.52 13.43,80.50 13.67,81.98 13.83,82.96 14.88,89.25 15.24,91.32 15.59,93.39"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="3.60" shape="-24.92,19.18 -27.51,20.68"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.23" width="4.09" shape="-19.49,16.96 -20.72,17.22 -21.57,17.40 -22.38,17.70 -23.48,18.29"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.01" length="1.84" width="3.50" shape="-4.21,-25.85 -4.41,-25.49 -4.26,-25.16 -3.93,-24.79 -3.65,-24.30"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.50" length="1.13" width="3.50" shape="-4.42,-26.93 -4.25,-26.63 -4.05,-26.40 -3.94,-26.21 -4.06,-25.99"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.58" length="3.57" width="4.02" shape="-10.45,-18.16 -10.66,-19.24 -10.43,-19.89 -9.78,-20.10 -8.70,-19.87"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.75" width="4.05" shape="8.96,14.38 7.49,16.07 6.80,17.48 6.49,19.09 6.17,21.37"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="8.20" width="4.00" shape="8.96,14.38 7.21,16.03 5.82,16.96 4.24,17.56 1.89,18.19"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" speed="8.33" length="8.06" width="4.00" shape="0.65,18.48 -1.72,18.87 -3.40,19.11 -5.02,18.94 -7.21,18.14"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.17" width="4.00" shape="-2.85,23.57 -3.89,21.69 -4.55,20.29 -5.46,19.18 -7.21,18.14"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.41" width="4.42" shape="-7.39,18.06 -10.19,16.84 -12.27,16.22 -14.42,16.14 -17.43,16.54"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" speed="8.33" length="11.76" width="2.24" shape="-7.39,18.06 -10.28,16.75 -12.42,15.51 -14.32,13.77 -16.49,10.94"/>
        <lane id=":ring2_1_1" index="1" speed="8.33" length="11.76" width="2.24" shape="-7.39,18.06 -10.11,16.55 -11.83,14.86 -13.18,12.59 -14.81,9.40"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" speed="8.33" length="10.45" width="2.24" shape="-17.06,9.94 -18.49,7.11 -19.20,5.00 -19.31,2.80 -18.89,-0.32"/>
        <lane id=":ring3_0_1" index="1" speed="8.33" length="10.45" width="2.24" shape="-14.93,9.17 -16.27,6.50 -16.92,4.50 -16.99,2.42 -16.58,-0.54"/>
    </edge>
    <edge id=":ring3_2" function="internal">
        <lane id=":ring3_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="8.53" width="2.24" shape="-22.25,7.27 -20.59,5.41 -19.74,3.90 -19.30,2.17 -18.89,-0.32"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.49" width="4.06" shape="-14.93,-8.98 -13.18,-11.17 -12.13,-12.82 -11.47,-14.64 -10.87,-17.37"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="12.17" width="4.00" shape="-13.57,-7.11 -10.76,-10.30 -8.28,-12.62 -6.11,-14.05 -4.27,-14.60"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.27" length="9.24" width="4.00" shape="-1.69,-19.73 -0.51,-17.26 0.52,-15.60 1.97,-14.39 4.40,-13.31"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="8.68" width="4.00" shape="-4.07,-14.61 -1.51,-14.73 0.26,-14.61 1.98,-14.17 4.40,-13.31"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="4.27" width="5.02" shape="4.57,-13.25 8.25,-15.42"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="6.43" width="2.24" shape="4.57,-13.25 6.22,-12.61 7.30,-12.02 8.23,-11.21 9.43,-9.90"/>
        <lane id=":ring6_1_1" index="1" speed="8.33" length="6.43" width="2.24" shape="4.57,-13.25 6.15,-12.27 6.78,-11.03 7.24,-9.54 8.31,-7.81"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="12.30" width="4.00" shape="17.55,-1.55 16.07,1.42 15.06,4.06 14.05,6.70 12.56,9.67"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="8.33" length="14.26" width="4.00" shape="13.22,-4.11 14.25,-0.35 14.48,3.20 13.92,6.54 12.56,9.67"/>
    </edge>

    <edge id="e1" from="j23" to="j19" priority="1" shape="-72.20,53.83 -72.49,54.05 -73.29,54.64 -74.08,55.25 -74.88,55.86 -75.66,56.48 -76.44,57.10 -77.22,57.73 -77.61,58.05 -78.38,58.69 -79.14,59.33 -79.52,59.66 -80.28,60.31 -88.55,67.56">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.19" width="4.86" shape="-70.73,55.77 -71.04,56.00 -71.83,56.58 -72.60,57.18 -73.39,57.78 -74.15,58.38 -74.92,59.00 -75.69,59.62 -76.06,59.92 -76.82,60.55 -77.57,61.18 -77.94,61.50 -78.69,62.15 -86.95,69.39"/>
    </edge>
    <edge id="e12r" from="j25" to="j8" priority="1" shape="-6.78,-28.92 -6.56,-28.15 -6.43,-27.66 -6.29,-27.18 -6.11,-26.49">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.56" width="3.50" shape="-5.10,-29.40 -4.87,-28.62 -4.74,-28.13 -4.60,-27.64 -4.42,-26.93"/>
    </edge>
    <edge id="e13_0" from="j9" to="j17" priority="1" shape="-8.48,-22.01 -8.84,-22.19">
        <lane id="e13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="4.02" shape="-8.70,-19.87 -8.88,-19.96"/>
    </edge>
    <edge id="e13_1" from="ring4" to="j9" priority="1" spreadType="center" shape="-11.18,-12.20 -11.95,-14.11 -11.77,-14.48 -11.61,-14.85 -11.46,-15.24 -11.32,-15.62 -11.20,-16.02 -11.11,-16.33 -11.01,-16.73 -10.92,-17.13 -10.84,-17.54 -10.77,-17.94 -10.72,-18.35 -10.45,-18.16">
        <lane id="e13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.32" width="4.06" shape="-10.87,-17.37 -10.84,-17.54 -10.77,-17.94 -10.72,-18.35 -10.45,-18.16"/>
    </edge>
    <edge id="e16r" from="j20" to="ring7" priority="1" spreadType="center" shape="20.25,-4.84 20.14,-4.77 19.87,-4.44 19.53,-4.14 19.25,-3.86 18.97,-3.56 18.70,-3.26 18.45,-2.94 18.21,-2.62 17.98,-2.28 17.80,-1.98 17.58,-1.60 17.37,-1.22 17.18,-0.83 16.99,-0.43 16.81,-0.03 16.65,0.37 16.50,0.78 14.40,1.28">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.14" width="3.94" shape="19.44,-4.05 19.25,-3.86 18.97,-3.56 18.70,-3.26 18.45,-2.94 18.21,-2.62 17.98,-2.28 17.80,-1.98 17.55,-1.55"/>
    </edge>
    <edge id="e18r" from="j15" to="ring1" priority="1" spreadType="center" shape="-1.21,26.99 -1.26,26.80 -1.38,26.38 -1.53,25.94 -1.73,25.69 -1.92,25.26 -2.12,24.86 -2.33,24.47 -2.54,24.08 -2.77,23.70 -3.01,23.33 -3.27,22.96 -3.40,22.77 -3.66,22.43 -3.92,22.13 -4.18,21.84 -4.46,21.56 -4.75,21.29 -5.05,21.04 -5.36,20.80 -5.67,20.57 -5.62,18.45">
        <lane id="e18r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.10" width="3.69" shape="-1.41,26.30 -1.53,25.94 -1.73,25.69 -1.92,25.26 -2.12,24.86 -2.33,24.47 -2.54,24.08 -2.77,23.70 -2.85,23.57"/>
    </edge>
    <edge id="e19" from="j24" to="j11" priority="1" shape="52.57,-36.39 54.68,-38.11 55.45,-38.74 57.01,-40.00 58.18,-40.94 58.96,-41.56 59.74,-42.18 63.12,-44.86 63.90,-45.48 65.07,-46.42 66.24,-47.36 67.02,-48.00 67.79,-48.63 68.56,-49.26 69.34,-49.90 70.49,-50.86 71.26,-51.50 72.40,-52.46 73.55,-53.43 220.92,-179.08">
        <lane id="e19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.60" width="3.70" shape="48.72,-41.12 50.82,-42.84 51.61,-43.48 53.18,-44.75 54.37,-45.70 55.16,-46.34 55.95,-46.96 59.33,-49.64 60.09,-50.24 61.25,-51.18 62.40,-52.10 63.15,-52.72 63.93,-53.35 64.69,-53.98 65.45,-54.60 66.58,-55.55 67.34,-56.18 68.47,-57.12 69.60,-58.08 216.96,-183.72"/>
        <lane id="e19_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.60" width="4.25" shape="51.23,-38.04 53.34,-39.76 54.11,-40.39 55.68,-41.65 56.85,-42.60 57.64,-43.22 58.42,-43.84 61.80,-46.52 62.57,-47.14 63.74,-48.08 64.90,-49.01 65.67,-49.64 66.44,-50.27 67.21,-50.90 67.98,-51.54 69.13,-52.49 69.90,-53.13 71.03,-54.08 72.18,-55.05 219.54,-180.70"/>
    </edge>
    <edge id="e19r" from="j11" to="j24" priority="1" shape="220.92,-179.08 73.55,-53.43 72.40,-52.46 71.26,-51.50 70.49,-50.86 69.34,-49.90 68.56,-49.26 67.79,-48.63 67.02,-48.00 66.24,-47.36 65.07,-46.42 63.90,-45.48 63.12,-44.86 59.74,-42.18 58.96,-41.56 58.18,-40.94 57.01,-40.00 55.45,-38.74 54.68,-38.11 52.57,-36.39">
        <lane id="e19r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.73" width="3.50" shape="222.06,-177.75 74.69,-52.10 73.53,-51.12 72.38,-50.16 71.61,-49.52 70.46,-48.55 69.67,-47.91 68.90,-47.28 68.13,-46.65 67.34,-46.00 66.17,-45.06 64.99,-44.11 64.21,-43.49 60.83,-40.81 60.05,-40.19 59.27,-39.57 58.11,-38.64 56.55,-37.38 55.79,-36.75 53.68,-35.03"/>
    </edge>
    <edge id="e1r" from="j19" to="j23" priority="1" shape="-88.55,67.56 -80.28,60.31 -79.52,59.66 -79.14,59.33 -78.38,58.69 -77.61,58.05 -77.22,57.73 -76.44,57.10 -75.66,56.48 -74.88,55.86 -74.08,55.25 -73.29,54.64 -72.49,54.05 -72.20,53.83">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.49" width="3.50" shape="-89.70,66.24 -81.43,58.99 -80.66,58.33 -80.27,58.00 -79.50,57.35 -78.73,56.70 -78.32,56.37 -77.53,55.73 -76.75,55.11 -75.96,54.48 -75.15,53.86 -74.34,53.24 -73.53,52.65 -73.26,52.43"/>
    </edge>
    <edge id="e20" from="ring0" to="j10" priority="1" spreadType="center" shape="7.08,15.87 5.70,24.23 5.72,24.72 5.75,25.16 5.79,25.60 5.84,26.03 5.98,26.91">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.60" width="4.05" shape="6.17,21.37 5.70,24.23 5.72,24.72 5.75,25.16 5.79,25.60 5.84,26.03 5.98,26.91"/>
    </edge>
    <edge id="e21" from="j25" to="j4" priority="1" shape="-14.03,-55.09 -14.28,-56.57 -14.44,-57.56 -14.60,-58.55 -14.85,-60.03 -15.03,-61.01 -15.20,-62.00 -15.37,-62.98 -15.64,-64.46 -15.91,-65.93 -46.23,-228.17">
        <lane id="e21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.02" width="3.50" shape="-15.76,-54.80 -16.01,-56.28 -16.17,-57.28 -16.33,-58.26 -16.57,-59.73 -16.75,-60.70 -16.92,-61.70 -17.09,-62.67 -17.36,-64.14 -17.63,-65.61 -47.95,-227.85"/>
    </edge>
    <edge id="e21r" from="j4" to="j25" priority="1" shape="-46.23,-228.17 -15.91,-65.93 -15.64,-64.46 -15.37,-62.98 -15.20,-62.00 -15.03,-61.01 -14.85,-60.03 -14.60,-58.55 -14.44,-57.56 -14.28,-56.57 -14.03,-55.09">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.11" width="3.50" shape="-41.07,-229.13 -10.75,-66.89 -10.48,-65.41 -10.20,-63.90 -10.03,-62.89 -9.86,-61.93 -9.68,-60.93 -9.42,-59.41 -9.26,-58.40 -9.10,-57.43 -8.85,-55.96"/>
        <lane id="e21r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.11" width="3.50" shape="-44.51,-228.49 -14.19,-66.25 -13.92,-64.78 -13.65,-63.29 -13.48,-62.30 -13.31,-61.32 -13.13,-60.33 -12.87,-58.84 -12.71,-57.84 -12.55,-56.86 -12.30,-55.38"/>
    </edge>
    <edge id="e22r" from="j10" to="j26" priority="1" shape="4.00,27.36 5.97,40.50 6.26,42.48 6.48,43.96 6.62,44.95 6.82,46.44 7.22,49.34">
        <lane id="e22r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.00" width="4.05" shape="6.00,27.06 7.97,40.20 8.26,42.18 8.48,43.67 8.63,44.67 8.83,46.17 9.19,48.83"/>
    </edge>
    <edge id="e23" from="ring6" to="j13" priority="1" spreadType="center" shape="4.40,-13.31 5.99,-16.64 8.49,-15.29 8.87,-15.19 9.24,-15.10 9.62,-15.02 9.99,-14.95 10.37,-14.89 10.75,-14.84 11.12,-14.80 11.50,-14.77 11.87,-14.75 12.25,-14.73 12.62,-14.72 12.94,-14.72 13.22,-14.74 13.40,-14.76 13.58,-14.79 13.77,-14.82 13.95,-14.86 14.13,-14.89 14.32,-14.93 14.58,-14.99 15.51,-11.82 15.67,-11.89">
        <lane id="e23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.73" width="5.02" shape="8.25,-15.42 8.49,-15.29 8.87,-15.19 9.24,-15.10 9.62,-15.02 9.99,-14.95 10.37,-14.89 10.75,-14.84 11.12,-14.80 11.50,-14.77 11.87,-14.75 12.25,-14.73 12.62,-14.72 12.94,-14.72 13.22,-14.74 13.40,-14.76 13.58,-14.79 13.77,-14.82 13.95,-14.86 14.13,-14.89 14.32,-14.93 14.58,-14.99 15.51,-11.82 17.33,-12.61"/>
    </edge>
    <edge id="e25r" from="j12" to="j21" priority="1" shape="28.40,-12.95 28.13,-12.68 27.76,-12.34 27.38,-12.02 26.99,-11.70 26.78,-11.54 26.37,-11.24 25.96,-10.95 25.55,-10.67 25.32,-10.52 23.86,-9.56">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.73" width="3.50" shape="29.52,-11.60 29.34,-11.41 28.92,-11.03 28.50,-10.67 28.08,-10.33 27.82,-10.13 27.39,-9.82 26.96,-9.51 26.53,-9.22 26.28,-9.06 24.94,-8.18"/>
    </edge>
    <edge id="e26r" from="j24" to="j12" priority="1" shape="31.28,-15.74 29.96,-14.46 28.40,-12.95">
        <lane id="e26r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.85" width="3.50" shape="32.50,-14.48 31.18,-13.20 29.73,-11.80"/>
    </edge>
    <edge id="e27" from="j13" to="j14" priority="1" shape="18.38,-10.99 18.81,-11.24 19.31,-11.53 19.86,-11.65 20.29,-11.83 20.75,-12.02 21.20,-12.22 21.62,-12.44 22.03,-12.70">
        <lane id="e27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.23" width="4.42" shape="17.46,-13.01 17.70,-13.15 18.50,-13.62 19.21,-13.76 19.48,-13.89"/>
    </edge>
    <edge id="e28" from="j14" to="j24" priority="1" shape="22.01,-12.69 24.04,-14.11 24.44,-14.40 24.85,-14.69 25.26,-14.98 25.90,-15.45 26.30,-15.75">
        <lane id="e28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="7.01" width="4.13" shape="22.07,-15.25 22.85,-15.80 23.24,-16.08 23.66,-16.38 24.05,-16.65 24.67,-17.11 27.73,-19.40"/>
    </edge>
    <edge id="e29r" from="j26" to="j15" priority="1" shape="5.25,49.68 4.87,47.92 4.66,46.95 4.36,45.48 3.95,43.52 3.76,42.54 3.56,41.56 3.27,40.09 0.91,27.97">
        <lane id="e29r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.47" width="3.64" shape="3.47,50.06 3.09,48.30 2.88,47.32 2.58,45.85 2.17,43.88 1.97,42.90 1.78,41.92 1.48,40.44 -0.74,29.02"/>
    </edge>
    <edge id="e2r" from="j0" to="j23" priority="1" shape="-31.56,21.41 -32.79,22.28 -33.60,22.86 -34.42,23.44 -35.23,24.02 -36.04,24.61 -36.85,25.20 -37.65,25.79 -38.86,26.68 -40.07,27.57 -40.87,28.17 -42.07,29.07 -42.87,29.67 -43.65,30.27">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.66" width="3.60" shape="-30.50,22.87 -31.75,23.75 -32.56,24.33 -33.38,24.91 -34.18,25.48 -34.98,26.06 -35.79,26.65 -36.58,27.24 -37.79,28.13 -39.00,29.02 -39.79,29.61 -40.99,30.51 -41.78,31.10 -42.33,31.53"/>
    </edge>
    <edge id="e3" from="j5" to="j0" priority="1" shape="-27.33,18.33 -27.85,18.70 -28.26,18.99 -28.66,19.29 -29.07,19.58 -29.91,20.21 -30.31,20.51 -30.71,20.80 -31.12,21.09 -31.53,21.38">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.69" width="3.60" shape="-27.51,20.68 -27.60,20.74 -28.00,21.03 -28.83,21.65 -29.24,21.96 -29.66,22.26 -30.08,22.56 -30.49,22.85"/>
    </edge>
    <edge id="e30" from="j26" to="j3" priority="1" shape="13.86,93.68 14.71,98.68 14.97,100.16 15.14,101.14 17.36,113.57 17.53,114.55 17.71,115.53 17.98,117.01 19.18,123.42">
        <lane id="e30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.18" width="3.50" shape="15.59,93.39 16.43,98.38 16.69,99.86 16.86,100.83 19.08,113.26 19.25,114.24 19.43,115.22 19.70,116.69 20.90,123.10"/>
    </edge>
    <edge id="e30r" from="j3" to="j26" priority="1" shape="19.18,123.42 17.98,117.01 17.71,115.53 17.53,114.55 17.36,113.57 15.14,101.14 14.97,100.16 14.71,98.68 13.86,93.68">
        <lane id="e30r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.24" width="3.50" shape="17.46,123.74 16.26,117.33 15.99,115.84 15.81,114.86 15.64,113.88 13.42,101.45 13.25,100.46 12.99,98.98 12.13,93.97"/>
    </edge>
    <edge id="e31r_0" from="j25" to="j16" priority="1" shape="-1.68,-33.55 -1.59,-33.46">
        <lane id="e31r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="5.22" shape="-0.39,-35.95 -0.25,-35.81"/>
    </edge>
    <edge id="e31r_1" from="j16" to="j24" priority="1" shape="-0.98,-33.38 -0.77,-32.67 -0.60,-32.51 -0.23,-32.18 0.23,-31.76 0.61,-31.43 0.98,-31.11 1.37,-30.78 1.75,-30.47 2.15,-30.16 2.54,-29.85 2.69,-29.73 3.09,-29.44 3.50,-29.15 3.91,-28.87 4.34,-28.60 4.76,-28.34 5.20,-28.09 5.66,-27.84 6.10,-27.60 6.54,-27.37 6.99,-27.15 7.45,-26.94 7.90,-26.73 8.36,-26.54 8.83,-26.35 9.18,-26.22 9.48,-26.10 9.95,-25.93 10.42,-25.76 10.89,-25.60 11.37,-25.44 11.85,-25.29 12.32,-25.14 12.80,-25.00 13.28,-24.86 13.80,-24.73 14.29,-24.61 14.78,-24.51 15.27,-24.42 15.76,-24.35 16.26,-24.28 16.75,-24.23 17.25,-24.20 17.84,-24.16 18.34,-24.13 18.84,-24.11 19.34,-24.09 19.84,-24.08 20.34,-24.08 20.84,-24.08 21.34,-24.08 21.62,-24.09 22.12,-24.11 22.26,-24.11">
        <lane id="e31r_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.86" width="5.33" shape="2.12,-33.64 2.36,-33.44 2.71,-33.14 3.07,-32.83 3.41,-32.56 3.80,-32.26 4.20,-31.93 4.28,-31.87 4.64,-31.61 5.02,-31.34 5.37,-31.10 5.75,-30.86 6.12,-30.63 6.49,-30.42 6.93,-30.18 7.36,-29.95 7.74,-29.75 8.13,-29.56 8.57,-29.36 8.97,-29.17 9.37,-29.01 9.80,-28.83 10.14,-28.71 10.42,-28.59 10.86,-28.44 11.30,-28.27 11.74,-28.13 12.19,-27.98 12.65,-27.83 13.10,-27.69 13.55,-27.56 13.97,-27.43 14.44,-27.32 14.87,-27.21 15.29,-27.13 15.70,-27.05 16.13,-26.99 16.58,-26.93 16.96,-26.89 17.42,-26.86 18.01,-26.82 18.47,-26.79 18.95,-26.77 19.42,-26.75 19.87,-26.74 20.34,-26.74 20.84,-26.74 21.31,-26.74 21.52,-26.75 22.04,-26.77 22.26,-26.77"/>
    </edge>
    <edge id="e34" from="j17" to="j1" priority="1" shape="-8.84,-22.19 -9.13,-23.84 -9.60,-26.54 -9.78,-27.60">
        <lane id="e34_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.33" width="3.50" shape="-10.91,-23.87 -11.32,-26.24 -11.48,-27.16"/>
    </edge>
    <edge id="e35r" from="j18" to="j2" priority="1" shape="-29.15,15.35 -28.74,15.06 -28.33,14.78 -27.92,14.50 -27.50,14.21 -27.09,13.94 -26.67,13.66 -26.25,13.38 -25.85,13.12">
        <lane id="e35r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.84" width="3.83" shape="-29.03,12.94 -28.57,12.62 -28.15,12.34 -27.73,12.07 -27.50,11.91"/>
    </edge>
    <edge id="e36r" from="j22" to="j18" priority="1" shape="-32.04,17.40 -31.65,17.09 -31.24,16.79 -30.78,16.47 -30.37,16.20 -29.95,15.91 -29.54,15.63 -29.15,15.35">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.00" width="3.74" shape="-33.09,15.85 -32.78,15.60 -32.33,15.27 -31.83,14.92 -31.47,14.68"/>
    </edge>
    <edge id="e38" from="ring2" to="j6" priority="1" spreadType="center" shape="-12.43,15.39 -13.91,16.81 -14.23,16.72 -14.56,16.64 -14.89,16.57 -15.22,16.52 -15.55,16.48 -15.88,16.46 -16.21,16.45 -16.55,16.45 -16.88,16.47 -17.24,16.51 -17.49,16.55 -17.78,16.60 -18.23,16.69 -18.67,16.78 -19.10,16.87 -19.54,16.97 -19.98,17.09 -20.21,17.15 -20.36,16.95 -20.87,17.16 -21.30,17.34 -21.47,17.42">
        <lane id="e38_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.11" width="4.42" shape="-17.43,16.54 -17.78,16.60 -18.23,16.69 -18.67,16.78 -19.10,16.87 -19.49,16.96"/>
    </edge>
    <edge id="e39r" from="j21" to="j20" priority="1">
        <lane id="e39r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.77" width="3.50" shape="24.69,-8.01 21.53,-5.95"/>
    </edge>
    <edge id="e4" from="j1" to="j25" priority="1" shape="-9.78,-27.60 -9.91,-28.35 -10.16,-29.83">
        <lane id="e4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.11" width="3.50" shape="-11.53,-27.45 -11.55,-27.56"/>
    </edge>
    <edge id="e40" from="j23" to="j22" priority="1" shape="-44.95,28.75 -44.08,27.93 -43.35,27.24 -42.99,26.90 -42.25,26.22 -41.52,25.55 -40.78,24.88 -40.40,24.54 -39.66,23.88 -38.91,23.21 -38.53,22.88 -37.78,22.22 -37.40,21.90 -36.65,21.24 -36.27,20.92 -35.51,20.27 -35.12,19.95 -34.36,19.31 -33.59,18.67 -32.82,18.03 -32.04,17.40">
        <lane id="e40_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.20" width="3.74" shape="-46.23,27.39 -45.36,26.57 -44.63,25.88 -44.26,25.53 -43.51,24.84 -42.78,24.17 -42.03,23.49 -41.65,23.15 -40.91,22.48 -40.15,21.81 -39.76,21.47 -39.01,20.81 -38.63,20.49 -37.88,19.83 -37.48,19.50 -36.72,18.84 -36.32,18.51 -35.56,17.88 -34.79,17.23 -34.01,16.58 -33.32,16.03"/>
    </edge>
    <edge id="e5r" from="j2" to="ring3" priority="1" spreadType="center" shape="-25.78,10.62 -25.45,10.38 -25.08,10.12 -24.72,9.84 -24.42,9.38 -24.06,9.06 -23.72,8.74 -23.38,8.43 -23.06,8.10 -22.73,7.78 -22.41,7.44 -22.28,7.31 -22.00,7.00 -21.76,6.70 -21.53,6.39 -21.32,6.07 -21.12,5.74 -20.94,5.40 -18.86,4.74">
        <lane id="e5r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.18" width="4.08" shape="-25.20,10.20 -25.08,10.12 -24.72,9.84 -24.42,9.38 -24.06,9.06 -23.72,8.74 -23.38,8.43 -23.06,8.10 -22.73,7.78 -22.41,7.44 -22.25,7.27"/>
    </edge>
    <edge id="e8" from="j6" to="j5" priority="1" shape="-24.01,16.24 -24.38,16.45 -24.81,16.70 -25.24,16.96 -25.66,17.22 -26.08,17.49 -26.50,17.77 -26.92,18.05 -27.33,18.33">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.70" width="4.09" shape="-23.48,18.29 -23.77,18.46 -24.17,18.70 -24.57,18.95 -24.92,19.18"/>
    </edge>
    <edge id="e9r_0" from="j8" to="j7" priority="1" shape="-6.11,-26.49 -6.32,-26.30">
        <lane id="e9r_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="3.50" shape="-4.06,-25.99 -4.21,-25.85"/>
    </edge>
    <edge id="e9r_1" from="j7" to="ring5" priority="1" spreadType="center" shape="-3.65,-24.30 -3.60,-24.15 -3.45,-23.70 -3.29,-23.25 -3.13,-22.80 -2.96,-22.34 -2.79,-21.87 -2.62,-21.44 -2.44,-20.99 -2.14,-20.65 -1.93,-20.21 -1.72,-19.78 -1.51,-19.35 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.16,-14.54">
        <lane id="e9r_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.00" width="3.50" shape="-3.65,-24.30 -3.60,-24.15 -3.45,-23.70 -3.29,-23.25 -3.13,-22.80 -2.96,-22.34 -2.79,-21.87 -2.62,-21.44 -2.44,-20.99 -2.14,-20.65 -1.93,-20.21 -1.69,-19.73"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="7.08,15.87 5.17,17.00 3.13,17.86 0.99,18.44 -1.21,18.73 -3.42,18.74 -5.62,18.45">
        <lane id="ring0_1_0" index="0" speed="8.33" length="1.28" width="4.00" shape="1.89,18.19 0.99,18.44 0.65,18.48"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="-5.62,18.45 -8.04,17.77 -10.32,16.75 -12.43,15.39">
        <lane id="ring1_2_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-7.21,18.14 -7.39,18.06"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-11.76,14.49 -13.26,13.20 -14.58,11.73 -15.71,10.10 -16.63,8.34 -17.31,6.49 -17.76,4.56">
        <lane id="ring2_3_0" index="0" speed="8.33" length="0.71" width="2.24" shape="-16.49,10.94 -16.67,10.68 -17.06,9.94"/>
        <lane id="ring2_3_1" index="1" speed="8.33" length="0.71" width="2.24" shape="-14.81,9.40 -14.93,9.17"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-17.76,4.56 -17.96,2.52 -17.89,0.48 -17.55,-1.54 -16.96,-3.49 -16.11,-5.35 -15.03,-7.09 -13.74,-8.67 -12.24,-10.06 -10.58,-11.25">
        <lane id="ring3_4_0" index="0" speed="8.33" length="8.49" width="2.24" shape="-18.89,-0.32 -18.64,-1.80 -18.01,-3.89 -17.10,-5.88 -15.94,-7.74 -14.93,-8.98"/>
        <lane id="ring3_4_1" index="1" speed="8.33" length="8.49" width="2.24" shape="-16.58,-0.54 -16.46,-1.28 -15.91,-3.09 -15.12,-4.82 -14.12,-6.44 -13.57,-7.11"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-11.18,-12.20 -9.09,-13.31 -6.86,-14.10 -4.55,-14.58 -2.20,-14.73 0.16,-14.54">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-4.27,-14.60 -4.07,-14.61"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="0.16,-14.54 2.32,-14.07 4.40,-13.31">
        <lane id="ring5_6_0" index="0" speed="8.33" length="0.18" width="4.00" shape="4.40,-13.31 4.57,-13.25"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="3.95,-12.29 5.66,-11.40 7.26,-10.31 8.71,-9.04 9.99,-7.59 11.08,-6.00 11.96,-4.28 12.63,-2.47 13.07,-0.59 13.28,1.33">
        <lane id="ring6_7_0" index="0" speed="8.33" length="5.87" width="2.24" shape="9.43,-9.90 10.88,-8.28 12.04,-6.57 12.99,-4.73 13.22,-4.11"/>
        <lane id="ring6_7_1" index="1" speed="8.33" length="5.87" width="2.24" shape="8.31,-7.81 9.10,-6.90 10.12,-5.43 10.92,-3.85"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="14.40,1.28 14.36,3.41 14.05,5.51 13.47,7.57 12.64,9.53 11.57,11.37 10.27,13.06 8.77,14.57 7.08,15.87">
        <lane id="ring7_0_0" index="0" speed="8.33" length="5.96" width="4.00" shape="12.56,9.67 11.57,11.37 10.27,13.06 8.96,14.38"/>
    </edge>

    <junction id="j0" type="priority" x="-31.56" y="21.41" incLanes="e3_0" intLanes=":j0_0_0" shape="-29.45,24.32 -31.53,21.38 -29.46,24.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="priority" x="-9.78" y="-27.60" incLanes="e34_0" intLanes=":j1_0_0" shape="-13.21,-26.86 -9.75,-27.45 -9.81,-27.75 -13.25,-27.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j10" type="priority" x="4.00" y="27.36" incLanes="e20_0" intLanes=":j10_0_0" shape="4.01,27.43 8.02,26.83 7.97,26.52 3.97,27.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="dead_end" x="220.92" y="-179.08" incLanes="e19_0 e19_1" intLanes="" shape="220.92,-179.08 215.76,-185.13 220.92,-179.08"/>
    <junction id="j12" type="priority" x="28.40" y="-12.95" incLanes="e26r_0" intLanes=":j12_0_0" shape="30.95,-10.55 28.51,-13.06 28.29,-12.84 30.76,-10.36">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="priority" x="18.55" y="-10.51" incLanes="e23_0" intLanes=":j13_0_0" shape="18.30,-10.94 16.08,-14.76 16.57,-15.03 18.59,-10.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="22.01" y="-12.69" incLanes="e27_0" intLanes=":j14_0_0" shape="23.26,-13.56 20.89,-16.95 19.99,-16.36 19.65,-16.20 19.29,-16.07 18.85,-15.96 18.25,-15.83 20.68,-11.99 21.73,-12.48 22.06,-12.68 22.37,-12.91 22.75,-13.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="0.91" y="27.97" incLanes="e29r_0" intLanes=":j15_0_0" shape="-2.53,29.36 1.05,28.67 0.85,27.60 0.78,27.23 0.70,26.86 0.57,26.42 0.38,25.83 -3.24,26.79 -2.84,27.70 -2.75,28.03 -2.69,28.38 -2.63,28.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j16" type="priority" x="-1.94" y="-33.11" incLanes="e31r_0_0" intLanes=":j16_0_0" shape="-0.13,-32.15 4.43,-35.17 1.04,-38.21 -2.65,-34.52">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j17" type="priority" x="-8.84" y="-22.19" incLanes="e13_0_0" intLanes=":j17_0_0" shape="-8.84,-17.69 -7.04,-21.29 -9.19,-24.17 -12.64,-23.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j18" type="priority" x="-29.15" y="15.35" incLanes="e36r_0" intLanes=":j18_0_0" shape="-27.92,14.50 -30.13,11.37 -32.56,13.16 -30.37,16.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j19" type="dead_end" x="-88.55" y="67.56" incLanes="e1_0" intLanes="" shape="-88.55,67.56 -85.35,71.21 -88.55,67.56"/>
    <junction id="j2" type="priority" x="-25.85" y="13.12" incLanes="e35r_0" intLanes=":j2_0_0" shape="-24.00,11.85 -26.40,8.54 -27.14,9.31 -27.41,9.54 -27.70,9.75 -28.54,10.30 -26.45,13.52">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j20" type="priority" x="20.39" y="-7.30" incLanes="e39r_0" intLanes=":j20_0_0" shape="22.49,-4.49 20.58,-7.42 19.63,-6.81 19.31,-6.59 19.00,-6.35 18.64,-6.03 18.19,-5.58 20.70,-2.52 21.30,-3.28 21.50,-3.58 21.72,-3.86 22.02,-4.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j21" type="priority" x="23.86" y="-9.56" incLanes="e25r_0" intLanes=":j21_0_0" shape="25.90,-6.72 23.98,-9.64 23.74,-9.48 25.65,-6.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j22" type="priority" x="-32.04" y="17.40" incLanes="e40_0" intLanes=":j22_0_0" shape="-31.93,17.31 -34.25,14.38 -34.50,14.58 -32.15,17.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j23" type="priority" x="-57.93" y="41.29" incLanes="e2r_0 e1r_0" intLanes=":j23_0_0 :j23_1_0" shape="-41.09,32.84 -47.52,26.03 -53.12,31.48 -57.15,35.64 -60.44,39.09 -63.84,42.42 -68.19,46.21 -74.31,51.04 -69.26,57.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j24" type="priority" x="37.42" y="-27.71" incLanes="e19r_0 e31r_1_0 e28_0" intLanes=":j24_0_0 :j24_1_0 :j24_2_0 :j24_3_0" shape="54.78,-33.68 47.55,-42.55 42.83,-38.46 39.24,-35.18 36.10,-32.67 32.68,-30.89 28.30,-29.83 22.24,-29.44 22.28,-24.11 24.69,-24.02 26.41,-23.76 27.43,-23.31 27.74,-22.69 27.36,-21.88 26.28,-20.90 33.72,-13.23">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="j25" type="priority" x="-7.85" y="-42.29" incLanes="e4_0 e21r_0 e21r_1" intLanes=":j25_0_0 :j25_1_0" shape="-13.24,-27.08 -3.41,-29.88 -3.97,-32.08 -4.18,-33.65 -4.06,-34.58 -3.60,-34.87 -2.81,-34.53 -1.68,-33.55 2.01,-37.24 -1.13,-40.52 -3.28,-43.17 -4.70,-45.65 -5.64,-48.36 -6.36,-51.75 -7.13,-56.26 -17.48,-54.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j26" type="priority" x="9.55" y="71.51" incLanes="e30r_0 e22r_0" intLanes=":j26_0_0 :j26_1_0" shape="10.41,94.27 17.31,93.09 11.18,48.40 1.69,50.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j3" type="dead_end" x="19.18" y="123.42" incLanes="e30_0" intLanes="" shape="19.18,123.42 22.62,122.78 19.18,123.42"/>
    <junction id="j4" type="dead_end" x="-46.23" y="-228.17" incLanes="e21_0" intLanes="" shape="-46.23,-228.17 -49.67,-227.53 -46.23,-228.17"/>
    <junction id="j5" type="priority" x="-27.33" y="18.33" incLanes="e8_0" intLanes=":j5_0_0" shape="-23.77,20.87 -26.08,17.49 -28.56,19.21 -26.47,22.15 -25.58,21.66 -25.20,21.54 -24.83,21.41 -24.39,21.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="-23.99" y="16.23" incLanes="e38_0" intLanes=":j6_0_0" shape="-19.65,19.28 -19.34,14.66 -21.34,15.09 -22.03,15.28 -22.70,15.55 -23.47,15.94 -24.49,16.51 -22.47,20.07 -21.49,19.62 -21.12,19.53 -20.73,19.48 -20.26,19.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-6.31" y="-26.31" incLanes="e9r_0_0" intLanes=":j7_0_0" shape="-5.31,-23.75 -1.99,-24.85 -2.15,-25.35 -4.50,-27.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-6.11" y="-26.49" incLanes="e12r_0" intLanes=":j8_0_0" shape="-2.72,-27.37 -6.11,-26.49 -3.76,-23.89 -2.95,-24.91 -2.71,-25.48 -2.60,-26.07 -2.60,-26.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-8.51" y="-22.03" incLanes="e13_1_0" intLanes=":j9_0_0" shape="-8.51,-22.03 -10.31,-18.43 -9.81,-20.19 -2.52,-30.54">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="7.08" y="15.87" incLanes="ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="10.19,15.98 7.73,12.78 5.56,14.72 4.67,15.25 3.69,15.63 2.47,15.98 0.85,16.41 2.94,19.98 3.73,19.92 3.99,20.05 4.14,20.27 4.21,20.61 4.17,21.04 8.17,21.70 8.44,19.36 8.56,18.52 8.83,17.75 9.33,16.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="-5.62" y="18.45" incLanes="ring0_1_0 e18r_0" intLanes=":ring1_0_0 :ring1_1_0" shape="0.40,20.53 0.91,16.39 -2.76,16.92 -4.51,16.81 -6.19,16.45 -7.81,15.84 -9.30,15.01 -10.40,18.91 -7.93,20.18 -7.15,20.80 -6.49,21.55 -5.78,22.53 -4.86,23.90 -0.89,23.26 -1.32,21.90 -1.21,21.39 -0.89,20.99 -0.35,20.70">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-12.43" y="15.39" incLanes="ring1_2_0" intLanes=":ring2_0_0 :ring2_1_0 :ring2_1_1" shape="-5.58,20.54 -3.34,17.01 -14.14,8.27 -17.25,11.81 -16.72,13.06 -16.81,13.54 -17.12,13.94 -17.66,14.26 -18.44,14.48 -16.39,18.66">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-18.86" y="4.74" incLanes="ring2_3_0 ring2_3_1 e5r_0" intLanes=":ring3_0_0 :ring3_0_1 :ring3_2_0" shape="-18.18,10.21 -13.66,9.12 -14.83,7.32 -15.56,5.86 -15.92,4.54 -15.97,3.16 -15.78,1.50 -15.43,-0.64 -20.04,-0.22 -20.68,2.01 -21.11,2.72 -21.67,3.38 -22.35,4.16 -23.21,5.23 -21.31,9.25 -20.17,8.58 -19.65,8.63 -19.14,8.92 -18.65,9.44">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-11.18" y="-12.20" incLanes="ring3_4_0 ring3_4_1" intLanes=":ring4_0_0 :ring4_1_0" shape="-1.98,-12.71 -3.93,-16.62 -6.06,-17.02 -6.84,-17.39 -7.58,-17.66 -8.41,-17.67 -9.46,-17.23 -12.90,-17.58 -13.38,-14.50 -13.59,-13.42 -13.94,-12.41 -14.58,-11.30 -15.61,-9.92 -12.89,-6.17 -11.01,-8.28 -9.15,-9.99 -7.32,-11.28 -5.52,-12.17 -3.73,-12.64">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="0.16" y="-14.54" incLanes="e9r_1_0 ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="4.14,-11.28 5.00,-15.22 0.18,-19.89 -3.56,-19.56 -3.22,-18.11 -3.39,-17.55 -3.78,-17.09 -4.40,-16.73 -5.24,-16.48 -5.54,-12.33">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="4.40" y="-13.31" incLanes="ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0 :ring6_1_1" shape="7.74,-6.75 9.97,-10.91 9.35,-11.74 9.44,-12.01 9.80,-12.19 10.43,-12.27 11.35,-12.26 4.46,-19.27 -4.51,-17.60 -5.89,-13.81">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="14.40" y="1.28" incLanes="e16r_0 ring6_7_0 ring6_7_1" intLanes=":ring7_0_0 :ring7_1_0" shape="18.63,0.72 16.55,-3.68 15.74,-3.00 15.35,-2.96 14.99,-3.16 14.66,-3.59 14.36,-4.25 9.74,-3.71 10.83,-1.23 11.52,1.14 11.82,3.40 11.72,5.56 11.21,7.61 10.31,9.56 14.71,9.77">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>

    <connection from="e12r" to="e9r_0" fromLane="0" toLane="0" via=":j8_0_0" dir="l" state="M"/>
    <connection from="e13_0" to="e34" fromLane="0" toLane="0" via=":j17_0_0" dir="l" state="M"/>
    <connection from="e13_1" to="e13_0" fromLane="0" toLane="0" via=":j9_0_0" dir="t" state="M"/>
    <connection from="e16r" to="ring7_0" fromLane="0" toLane="0" via=":ring7_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e18r" to="ring1_2" fromLane="0" toLane="0" via=":ring1_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e19r" to="e26r" fromLane="0" toLane="0" shape="53.68,-35.03 52.22,-33.51 51.84,-33.20 51.47,-32.89 51.09,-32.58 50.72,-32.26 50.36,-31.94 49.99,-31.62 49.62,-31.30 49.26,-30.97 48.90,-30.65 48.53,-30.32 48.17,-29.99 47.82,-29.66 47.46,-29.33 47.10,-28.99 46.75,-28.66 46.40,-28.32 46.05,-27.98 45.70,-27.64 43.69,-25.64 42.26,-24.23 41.18,-23.18 40.46,-22.47 38.17,-20.92 35.60,-20.48 34.90,-19.76 34.21,-19.04 33.49,-18.29 33.14,-17.93 32.79,-17.58 32.44,-17.22 32.09,-16.87 31.73,-16.52 31.11,-15.92 32.50,-14.48" via=":j24_0_0" dir="s" state="M"/>
    <connection from="e1r" to="e40" fromLane="0" toLane="0" shape="-73.26,52.43 -73.05,52.27 -72.87,52.14 -72.48,51.84 -72.09,51.53 -71.71,51.23 -71.32,50.92 -70.94,50.62 -70.56,50.31 -70.17,50.00 -69.79,49.68 -69.42,49.37 -69.04,49.05 -68.66,48.74 -68.29,48.42 -67.92,48.09 -67.55,47.77 -67.18,47.45 -66.81,47.12 -66.44,46.79 -65.22,45.69 -64.48,45.02 -63.75,44.35 -63.01,43.68 -62.28,43.00 -61.55,42.32 -60.82,41.64 -60.13,40.99 -59.77,40.65 -58.68,39.63 -57.96,38.94 -56.88,37.91 -55.81,36.87 -55.09,36.18 -54.38,35.48 -53.67,34.78 -52.96,34.09 -52.25,33.39 -51.19,32.33 -49.11,30.25 -48.39,29.54 -47.67,28.83 -47.31,28.48 -46.59,27.78 -46.23,27.39" via=":j23_1_0" dir="s" state="M"/>
    <connection from="e20" to="e22r" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e21r" to="e12r" fromLane="1" toLane="0" shape="-12.30,-55.38 -12.14,-54.35 -11.97,-53.26 -12.07,-50.66 -13.47,-49.93 -13.38,-49.43 -13.28,-48.94 -13.18,-48.44 -13.06,-47.95 -12.94,-47.46 -12.80,-46.98 -12.66,-46.49 -12.51,-46.01 -12.36,-45.53 -12.19,-45.06 -12.02,-44.58 -11.90,-44.27 -11.67,-43.69 -11.49,-43.23 -11.32,-42.76 -11.15,-42.30 -10.98,-41.83 -10.81,-41.36 -10.65,-40.89 -10.49,-40.41 -10.34,-39.94 -10.19,-39.46 -10.04,-38.99 -9.36,-36.71 -9.07,-35.75 -7.61,-30.86 -7.53,-30.58 -7.45,-30.32 -7.31,-29.85 -7.03,-28.89 -5.10,-29.40" via=":j25_1_0" dir="s" state="M"/>
    <connection from="e22r" to="e30" fromLane="0" toLane="0" shape="9.19,48.83 11.56,67.68 11.69,68.67 11.96,70.65 12.24,72.62 12.38,73.60 12.67,75.58 12.97,77.55 13.27,79.52 13.43,80.50 13.67,81.98 13.83,82.96 14.88,89.25 15.24,91.32 15.59,93.39" via=":j26_1_0" dir="s" state="M"/>
    <connection from="e23" to="e27" fromLane="0" toLane="0" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e25r" to="e39r" fromLane="0" toLane="0" via=":j21_0_0" dir="s" state="M"/>
    <connection from="e26r" to="e25r" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e27" to="e28" fromLane="0" toLane="0" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e28" to="e19" fromLane="0" toLane="1" shape="27.73,-19.40 23.98,-18.85 27.14,-21.08 27.94,-21.65 29.14,-22.54 29.93,-23.13 30.71,-23.73 31.49,-24.33 32.66,-25.25 34.50,-26.72 38.50,-29.96 39.66,-30.90 40.80,-31.85 41.95,-32.80 42.72,-33.43 43.48,-34.06 44.62,-35.02 45.39,-35.65 46.15,-36.28 49.92,-36.32 51.23,-38.04" via=":j24_3_0" dir="s" state="M"/>
    <connection from="e29r" to="e18r" fromLane="0" toLane="0" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e1" fromLane="0" toLane="0" shape="-42.33,31.53 -43.19,32.52 -43.96,33.15 -45.12,34.09 -45.89,34.73 -46.66,35.36 -47.38,35.97 -48.53,36.93 -49.29,37.57 -50.04,38.21 -50.80,38.85 -51.93,39.83 -52.68,40.47 -53.43,41.13 -54.17,41.78 -55.29,42.76 -56.41,43.74 -57.15,44.40 -57.89,45.06 -58.26,45.39 -59.00,46.05 -60.11,47.04 -61.22,48.04 -61.96,48.70 -62.70,49.36 -63.43,50.02 -63.81,50.36 -64.20,50.70 -64.58,51.04 -64.97,51.37 -65.36,51.71 -65.75,52.04 -66.14,52.37 -66.53,52.69 -66.93,53.02 -67.32,53.34 -67.72,53.66 -68.12,53.98 -68.52,54.30 -68.93,54.62 -69.33,54.93 -69.74,55.24 -70.15,55.55 -70.40,55.74 -70.73,55.77" via=":j23_0_0" dir="s" state="M"/>
    <connection from="e3" to="e2r" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e30r" to="e29r" fromLane="0" toLane="0" shape="12.13,93.97 11.78,91.90 11.43,89.83 10.76,85.88 10.59,84.90 10.24,82.93 10.07,81.96 9.80,80.48 9.53,79.01 9.34,78.04 9.06,76.57 8.78,75.10 8.49,73.63 8.10,71.68 7.90,70.70 7.60,69.24 7.39,68.26 7.08,66.80 6.87,65.83 3.47,50.06" via=":j26_0_0" dir="s" state="M"/>
    <connection from="e31r_0" to="e31r_1" fromLane="0" toLane="0" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e31r_1" to="e19" fromLane="0" toLane="0" via=":j24_1_0" dir="s" state="M"/>
    <connection from="e31r_1" to="e26r" fromLane="0" toLane="0" via=":j24_2_0" dir="l" state="m"/>
    <connection from="e34" to="e4" fromLane="0" toLane="0" via=":j1_0_0" dir="s" state="M"/>
    <connection from="e35r" to="e5r" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e36r" to="e35r" fromLane="0" toLane="0" via=":j18_0_0" dir="s" state="M"/>
    <connection from="e38" to="e8" fromLane="0" toLane="0" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e39r" to="e16r" fromLane="0" toLane="0" via=":j20_0_0" dir="s" state="M"/>
    <connection from="e4" to="e21" fromLane="0" toLane="0" shape="-11.55,-27.56 -13.37,-29.30 -13.68,-31.21 -13.92,-32.70 -14.08,-33.70 -14.39,-35.69 -14.54,-36.69 -14.77,-38.18 -14.91,-39.17 -15.11,-40.50 -15.65,-44.23 -15.79,-45.21 -16.01,-46.68 -14.26,-48.46 -15.43,-52.72 -15.45,-52.82 -15.60,-53.80 -15.76,-54.80" via=":j25_0_0" dir="s" state="M"/>
    <connection from="e40" to="e36r" fromLane="0" toLane="0" via=":j22_0_0" dir="s" state="M"/>
    <connection from="e5r" to="ring3_4" fromLane="0" toLane="0" via=":ring3_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e8" to="e3" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e9r_0" to="e9r_1" fromLane="0" toLane="0" via=":j7_0_0" dir="r" state="M"/>
    <connection from="e9r_1" to="ring5_6" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_0_0" dir="s" state="M"/>
    <connection from="ring1_2" to="e38" fromLane="0" toLane="0" via=":ring2_0_0" dir="r" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="1" via=":ring2_1_1" dir="s" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="1" toLane="1" via=":ring3_0_1" dir="s" state="M"/>
    <connection from="ring3_4" to="e13_1" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="1" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="e23" fromLane="0" toLane="0" via=":ring6_0_0" dir="r" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="1" via=":ring6_1_1" dir="s" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="e20" fromLane="0" toLane="0" via=":ring0_0_0" dir="R" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e22r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e25r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e18r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e31r_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j17_0" to="e34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j18_0" to="e35r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e5r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_0" to="e16r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_0" to="e39r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_0" to="e36r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_0" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_1" to="e40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j24_0" to="e26r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j24_1" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j24_2" to="e26r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j24_3" to="e19" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j25_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j25_1" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j26_0" to="e29r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j26_1" to="e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e9r_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":j8_0" to="e9r_0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j9_0" to="e13_0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":ring0_0" to="e20" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring2_0" to="e38" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring3_0" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring3_0" to="ring3_4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring3_2" to="ring3_4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_0" to="e13_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="ring5_6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="e23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring7_0" to="ring7_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring7_1" to="ring7_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0"/>

</net>
