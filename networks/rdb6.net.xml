<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T13:49:02.111771+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <opendrive-files value="/work/shared/reference/ogrit_maps/rdb6.xodr"/>
    </input>

    <output>
        <output-file value="rdb6.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-88.55,-228.17,220.92,123.42" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=48.79151402289521 +lon_0=11.37743667580125 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m  +vunits=m +no_defs "/>

    <type id="driving" priority="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.65"/>

    <edge id=":13#1_0" function="internal">
        <lane id=":13#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.88" length="2.67" width="4.02" shape="-10.46,-18.36 -10.38,-19.11 -10.24,-19.82 -10.26,-20.42 -10.67,-20.86"/>
    </edge>
    <edge id=":136_0" function="internal">
        <lane id=":136_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="28.00" width="3.50" shape="-11.71,-28.52 -13.68,-31.21 -13.92,-32.70 -14.08,-33.70 -14.39,-35.69 -14.54,-36.69 -14.77,-38.18 -14.91,-39.17 -15.11,-40.50 -15.65,-44.23 -15.79,-45.21 -16.01,-46.68 -14.26,-48.46 -15.43,-52.72 -15.45,-52.82 -15.60,-53.80 -15.76,-54.80">
            <param key="origId" value="140_2"/>
        </lane>
    </edge>
    <edge id=":136_1" function="internal">
        <lane id=":136_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="28.39" width="3.50" shape="-12.31,-55.38 -12.14,-54.35 -11.97,-53.26 -12.07,-50.66 -13.47,-49.93 -13.38,-49.43 -13.28,-48.94 -13.18,-48.44 -13.06,-47.95 -12.94,-47.46 -12.80,-46.98 -12.66,-46.49 -12.51,-46.01 -12.36,-45.53 -12.19,-45.06 -12.02,-44.58 -11.90,-44.27 -11.67,-43.69 -11.49,-43.23 -11.32,-42.76 -11.15,-42.30 -10.98,-41.83 -10.81,-41.36 -10.65,-40.89 -10.49,-40.41 -10.34,-39.94 -10.19,-39.46 -10.04,-38.99 -9.36,-36.71 -9.07,-35.75 -7.61,-30.86 -7.53,-30.58 -7.45,-30.32 -7.31,-29.85 -7.02,-28.85">
            <param key="origId" value="145_-1"/>
        </lane>
    </edge>
    <edge id=":159_0" function="internal">
        <lane id=":159_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="44.77" width="3.64" shape="12.14,93.97 11.78,91.90 11.43,89.83 10.76,85.88 10.59,84.90 10.24,82.93 10.07,81.96 9.80,80.48 9.53,79.01 9.34,78.04 9.06,76.57 8.78,75.10 8.49,73.63 8.10,71.68 7.90,70.70 7.60,69.24 7.39,68.26 7.08,66.80 6.87,65.83 3.47,50.06">
            <param key="origId" value="165_-1"/>
        </lane>
    </edge>
    <edge id=":159_1" function="internal">
        <lane id=":159_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="45.18" width="3.50" shape="9.17,48.68 11.56,67.68 11.69,68.67 11.96,70.65 12.24,72.62 12.38,73.60 12.67,75.58 12.97,77.55 13.27,79.52 13.43,80.50 13.67,81.98 13.83,82.96 14.88,89.25 15.24,91.32 15.59,93.39">
            <param key="origId" value="162_-1"/>
        </lane>
    </edge>
    <edge id=":170_0" function="internal">
        <lane id=":170_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.31" length="20.48" width="4.42" shape="-2.50,24.15 -2.77,23.70 -3.01,23.33 -3.27,22.96 -3.40,22.77 -3.66,22.43 -3.92,22.13 -4.18,21.84 -4.46,21.56 -4.75,21.29 -5.05,21.04 -5.36,20.80 -5.67,20.57 -6.00,20.35 -6.33,20.14 -6.67,19.95 -7.01,19.77 -7.36,19.60 -8.94,18.85 -9.07,18.79 -9.55,18.58 -9.99,18.37 -10.50,18.11 -13.26,17.04 -13.59,16.92 -13.91,16.81 -14.23,16.72 -14.56,16.64 -14.89,16.57 -15.22,16.52 -15.55,16.48 -15.88,16.46 -16.21,16.45 -16.55,16.45 -16.88,16.47 -17.24,16.51 -17.49,16.55 -17.78,16.60 -18.23,16.69 -18.67,16.78 -19.10,16.87 -19.54,16.97 -19.98,17.09 -20.36,16.95">
            <param key="origId" value="235_-1"/>
        </lane>
    </edge>
    <edge id=":170_1" function="internal">
        <lane id=":170_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="36.09" width="4.41" shape="-2.52,24.15 -2.79,23.71 -3.03,23.34 -3.29,22.96 -3.42,22.78 -3.68,22.44 -3.93,22.14 -4.20,21.85 -4.48,21.57 -4.77,21.30 -5.07,21.05 -5.37,20.81 -5.69,20.58 -6.01,20.36 -6.34,20.16 -6.68,19.96 -7.03,19.78 -7.38,19.61 -8.94,18.87 -8.01,16.39 -8.17,15.82 -8.60,15.62 -9.02,15.40 -9.44,15.16 -9.84,14.92 -10.24,14.66 -10.63,14.39 -11.01,14.11 -11.38,13.81 -11.74,13.51 -12.09,13.19 -12.43,12.86 -12.76,12.52 -13.07,12.17 -13.38,11.81 -13.67,11.43 -13.96,11.05 -14.23,10.66 -14.48,10.27 -14.73,9.86 -14.96,9.44 -15.12,9.13 -15.17,9.03 -15.38,8.60 -15.57,8.16 -15.78,7.62 -15.94,7.17 -16.08,6.72 -16.21,6.26 -16.33,5.80 -16.42,5.34 -16.51,4.87 -16.57,4.40 -16.63,3.93 -16.67,3.46 -16.69,2.99 -16.69,2.52 -16.69,2.04 -16.66,1.57 -16.62,1.10 -16.57,0.63 -16.50,0.16 -16.42,-0.31 -16.32,-0.77 -16.20,-1.23 -18.25,-4.51">
            <param key="origId" value="386_-2"/>
        </lane>
    </edge>
    <edge id=":170_2" function="internal">
        <lane id=":170_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.71" length="42.70" width="4.41" shape="13.92,9.73 12.34,12.55 12.01,13.01 11.67,13.47 11.33,13.90 11.22,14.02 10.94,14.35 10.56,14.77 10.16,15.18 9.75,15.57 9.32,15.95 8.89,16.32 8.44,16.68 7.98,17.01 7.51,17.34 7.02,17.65 6.53,17.94 6.03,18.21 5.52,18.47 5.00,18.71 4.58,18.89 4.06,19.10 3.53,19.30 2.98,19.47 2.43,19.64 1.90,19.77 1.74,19.81 1.31,19.90 0.76,20.01 0.37,20.07 0.17,20.10 -0.36,20.16 -0.52,20.17 -0.96,20.21 -1.53,20.24 -2.10,20.25 -2.67,20.24 -3.25,20.21 -3.82,20.16 -4.39,20.10 -4.96,20.02 -5.52,19.91 -6.08,19.79 -6.64,19.65 -7.19,19.50 -7.74,19.32 -8.33,19.11 -8.65,18.99 -8.94,18.87 -9.07,18.81 -9.39,18.46 -9.90,18.22 -10.41,17.96 -10.89,17.70 -11.02,17.62 -11.40,17.40 -11.88,17.10 -12.35,16.78 -12.81,16.44 -13.26,16.09 -13.70,15.73 -14.12,15.35 -14.54,14.96 -14.94,14.56 -15.33,14.14 -15.70,13.71 -16.07,13.27 -16.41,12.82 -16.74,12.35 -17.06,11.87 -17.36,11.39 -17.64,10.91 -17.72,10.76 -17.84,10.54 -17.93,10.37 -18.17,9.87 -18.39,9.37 -18.47,9.19 -18.67,8.69 -18.86,8.15 -18.99,7.77">
            <param key="origId" value="255_-4"/>
        </lane>
    </edge>
    <edge id=":170_4" function="internal">
        <lane id=":170_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.71" length="12.59" width="4.41" shape="-18.99,7.77 -19.04,7.60 -19.20,7.05 -19.34,6.49 -19.46,5.93 -19.56,5.37 -19.65,4.80 -19.71,4.23 -19.76,3.66 -19.78,3.08 -19.79,2.51 -19.78,1.94 -19.75,1.36 -19.71,0.79 -19.64,0.22 -19.56,-0.35 -19.45,-0.91 -19.33,-1.47 -19.20,-2.03 -19.05,-2.55 -18.25,-4.51">
            <param key="origId" value="255_-4"/>
        </lane>
    </edge>
    <edge id=":170_3" function="internal">
        <lane id=":170_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="14.19" width="4.41" shape="-23.36,8.41 -23.06,8.10 -22.73,7.78 -22.41,7.44 -22.28,7.31 -22.00,7.00 -21.76,6.70 -21.53,6.39 -21.32,6.07 -21.12,5.74 -20.94,5.40 -20.77,5.05 -20.62,4.70 -20.48,4.34 -20.37,3.97 -20.27,3.60 -20.17,3.19 -19.51,-0.35 -19.40,-0.91 -19.27,-1.46 -19.13,-2.02 -18.97,-2.54 -18.25,-4.51">
            <param key="origId" value="409_-1"/>
        </lane>
    </edge>
    <edge id=":22.20_0" function="internal">
        <lane id=":22.20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.30" width="4.05" shape="5.98,26.91 6.02,27.20"/>
    </edge>
    <edge id=":24.19_0" function="internal">
        <lane id=":24.19_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.08" length="5.66" width="3.50" shape="219.54,-180.70 221.28,-180.90 222.27,-180.48 222.53,-179.43 222.06,-177.75"/>
    </edge>
    <edge id=":26.25_0" function="internal">
        <lane id=":26.25_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.29" width="3.50" shape="29.73,-11.80 29.52,-11.60"/>
    </edge>
    <edge id=":27.23_0" function="internal">
        <lane id=":27.23_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.39" width="4.42" shape="15.67,-11.89 16.58,-12.31 17.18,-12.67 17.76,-13.04 18.66,-13.50"/>
    </edge>
    <edge id=":28.27_0" function="internal">
        <lane id=":28.27_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.65" width="4.13" shape="18.84,-13.59 19.83,-14.03 20.51,-14.32 21.17,-14.66 22.07,-15.25"/>
    </edge>
    <edge id=":29.18_0" function="internal">
        <lane id=":29.18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.87" width="3.69" shape="-0.59,29.79 -1.21,26.99"/>
    </edge>
    <edge id=":3.2_0" function="internal">
        <lane id=":3.2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.10" width="3.60" shape="-30.49,22.85 -30.50,22.87"/>
    </edge>
    <edge id=":31#1_0" function="internal">
        <lane id=":31#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.58" width="5.33" shape="-0.25,-35.81 0.34,-35.32 0.80,-35.04 1.23,-34.73 1.69,-34.14"/>
    </edge>
    <edge id=":33.11_0" function="internal">
        <lane id=":33.11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.12" width="4.39" shape="-18.17,-4.70 -18.24,-4.59"/>
    </edge>
    <edge id=":34.13_0" function="internal">
        <lane id=":34.13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.43" length="2.93" width="3.50" shape="-10.84,-20.95 -10.91,-23.87"/>
    </edge>
    <edge id=":36.35_0" function="internal">
        <lane id=":36.35_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="3.10" width="3.83" shape="-31.53,14.72 -29.00,12.92"/>
    </edge>
    <edge id=":37.1_0" function="internal">
        <lane id=":37.1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.28" length="6.10" width="3.50" shape="-86.95,69.39 -88.82,69.63 -89.90,69.19 -90.19,68.06 -89.70,66.24"/>
    </edge>
    <edge id=":39.16_0" function="internal">
        <lane id=":39.16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.97" width="3.94" shape="22.60,-6.65 20.25,-4.84"/>
    </edge>
    <edge id=":39.25_0" function="internal">
        <lane id=":39.25_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.30" width="3.50" shape="24.94,-8.18 24.69,-8.01"/>
    </edge>
    <edge id=":4.34_0" function="internal">
        <lane id=":4.34_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="1.18" width="3.50" shape="-11.48,-27.16 -11.68,-28.32"/>
    </edge>
    <edge id=":40.36_0" function="internal">
        <lane id=":40.36_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="0.30" width="3.74" shape="-33.33,16.03 -33.09,15.85"/>
    </edge>
    <edge id=":41.0_0" function="internal">
        <lane id=":41.0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="0.10" width="4.14" shape="13.97,9.53 14.02,9.56"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="37.54" width="4.86" shape="-42.19,31.42 -43.19,32.52 -43.96,33.15 -45.12,34.09 -45.89,34.73 -46.66,35.36 -47.38,35.97 -48.53,36.93 -49.29,37.57 -50.04,38.21 -50.80,38.85 -51.93,39.83 -52.68,40.47 -53.43,41.13 -54.17,41.78 -55.29,42.76 -56.41,43.74 -57.15,44.40 -57.89,45.06 -58.26,45.39 -59.00,46.05 -60.11,47.04 -61.22,48.04 -61.96,48.70 -62.70,49.36 -63.43,50.02 -63.81,50.36 -64.20,50.70 -64.58,51.04 -64.97,51.37 -65.36,51.71 -65.75,52.04 -66.14,52.37 -66.53,52.69 -66.93,53.02 -67.32,53.34 -67.72,53.66 -68.12,53.98 -68.52,54.30 -68.93,54.62 -69.33,54.93 -69.74,55.24 -70.15,55.55 -70.40,55.74 -70.62,55.90">
            <param key="origId" value="43_-1"/>
        </lane>
    </edge>
    <edge id=":42_1" function="internal">
        <lane id=":42_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="36.88" width="3.74" shape="-73.27,52.44 -73.05,52.27 -72.87,52.14 -72.48,51.84 -72.09,51.53 -71.71,51.23 -71.32,50.92 -70.94,50.62 -70.56,50.31 -70.17,50.00 -69.79,49.68 -69.42,49.37 -69.04,49.05 -68.66,48.74 -68.29,48.42 -67.92,48.09 -67.55,47.77 -67.18,47.45 -66.81,47.12 -66.44,46.79 -65.22,45.69 -64.48,45.02 -63.75,44.35 -63.01,43.68 -62.28,43.00 -61.55,42.32 -60.82,41.64 -60.13,40.99 -59.77,40.65 -58.68,39.63 -57.96,38.94 -56.88,37.91 -55.81,36.87 -55.09,36.18 -54.38,35.48 -53.67,34.78 -52.96,34.09 -52.25,33.39 -51.19,32.33 -49.11,30.25 -48.39,29.54 -47.67,28.83 -47.31,28.48 -46.59,27.78 -46.21,27.42">
            <param key="origId" value="49_-1"/>
        </lane>
    </edge>
    <edge id=":5.35_0" function="internal">
        <lane id=":5.35_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.91" width="4.08" shape="-28.13,12.33 -25.78,10.62"/>
    </edge>
    <edge id=":56_0" function="internal">
        <lane id=":56_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="30.01" width="3.50" shape="53.84,-34.84 52.22,-33.51 51.84,-33.20 51.47,-32.89 51.09,-32.58 50.72,-32.26 50.36,-31.94 49.99,-31.62 49.62,-31.30 49.26,-30.97 48.90,-30.65 48.53,-30.32 48.17,-29.99 47.82,-29.66 47.46,-29.33 47.10,-28.99 46.75,-28.66 46.40,-28.32 46.05,-27.98 45.70,-27.64 43.69,-25.64 42.26,-24.23 41.18,-23.18 40.46,-22.47 38.17,-20.92 35.60,-20.48 34.90,-19.76 34.21,-19.04 33.49,-18.29 33.14,-17.93 32.79,-17.58 32.44,-17.22 32.09,-16.87 31.73,-16.52 31.11,-15.92">
            <param key="origId" value="59_-1"/>
        </lane>
    </edge>
    <edge id=":56_1" function="internal">
        <lane id=":56_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="30.34" width="3.70" shape="22.26,-26.77 27.41,-28.14 34.46,-31.59 42.01,-36.22 48.71,-41.12"/>
    </edge>
    <edge id=":56_2" function="internal">
        <lane id=":56_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.89" length="21.12" width="3.50" shape="22.26,-26.77 28.51,-25.75 33.10,-22.97 34.84,-19.02 32.50,-14.48"/>
    </edge>
    <edge id=":56_3" function="internal">
        <lane id=":56_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="15.88" length="31.08" width="4.25" shape="26.49,-20.62 27.14,-21.08 27.94,-21.65 29.14,-22.54 29.93,-23.13 30.71,-23.73 31.49,-24.33 32.66,-25.25 34.50,-26.72 38.50,-29.96 39.66,-30.90 40.80,-31.85 41.95,-32.80 42.72,-33.43 43.48,-34.06 44.62,-35.02 45.39,-35.65 46.15,-36.28 49.92,-36.32 51.23,-38.04">
            <param key="origId" value="63_2"/>
        </lane>
    </edge>
    <edge id=":6.30_0" function="internal">
        <lane id=":6.30_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="20.90,123.10 20.28,124.55 19.50,125.14 18.56,124.87 17.46,123.74"/>
    </edge>
    <edge id=":7.21_0" function="internal">
        <lane id=":7.21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.82" length="5.11" width="3.50" shape="-47.95,-227.85 -47.33,-229.30 -46.55,-229.89 -45.61,-229.62 -44.51,-228.49"/>
    </edge>
    <edge id=":75_0" function="internal">
        <lane id=":75_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="16.38" length="13.43" width="4.14" shape="18.67,-3.22 18.45,-2.94 18.21,-2.62 17.98,-2.28 17.80,-1.98 17.58,-1.60 17.37,-1.22 17.18,-0.83 16.99,-0.43 16.81,-0.03 16.65,0.37 16.50,0.78 16.36,1.19 16.23,1.61 16.11,2.03 14.93,6.70 14.79,7.25 14.63,7.79 14.07,9.30">
            <param key="origId" value="77_-2"/>
        </lane>
    </edge>
    <edge id=":75_1" function="internal">
        <lane id=":75_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.22" length="19.21" width="5.02" shape="-1.29,-18.92 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.45,-16.48 0.74,-16.19 1.05,-15.91 1.36,-15.64 1.68,-15.39 2.01,-15.15 2.35,-14.93 2.70,-14.72 3.06,-14.52 3.42,-14.34 3.81,-14.16 4.02,-14.07 4.77,-13.75 7.41,-12.71 7.84,-12.56 8.26,-12.43 8.69,-12.30 9.12,-12.19 9.56,-12.09 9.99,-11.99 10.43,-11.91 10.86,-11.84 11.30,-11.78 11.74,-11.72 12.18,-11.68 12.60,-11.64 13.01,-11.63 13.37,-11.63 13.72,-11.65 14.08,-11.68 14.43,-11.73 14.78,-11.80 15.13,-11.87 15.45,-11.96">
            <param key="origId" value="133_-1"/>
        </lane>
    </edge>
    <edge id=":75_2" function="internal">
        <lane id=":75_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="35.57" width="4.14" shape="-1.29,-18.92 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.45,-16.48 0.74,-16.19 1.05,-15.91 1.36,-15.64 1.68,-15.39 2.01,-15.15 2.35,-14.93 2.70,-14.72 3.06,-14.52 3.42,-14.34 3.81,-14.16 4.02,-14.07 4.79,-13.75 4.20,-11.13 4.45,-10.55 4.87,-10.33 5.28,-10.10 5.69,-9.85 6.09,-9.59 6.48,-9.32 6.85,-9.04 7.22,-8.74 7.59,-8.44 7.94,-8.12 8.28,-7.79 8.60,-7.45 8.92,-7.10 9.23,-6.74 9.52,-6.37 9.80,-5.99 10.07,-5.60 10.33,-5.20 10.58,-4.79 10.68,-4.60 10.81,-4.38 10.90,-4.20 11.02,-3.96 11.23,-3.53 11.42,-3.09 11.63,-2.55 11.79,-2.10 11.93,-1.65 12.06,-1.19 12.17,-0.73 12.27,-0.27 12.36,0.20 12.42,0.66 12.48,1.14 12.51,1.61 12.54,2.08 12.54,2.55 12.54,3.03 12.51,3.50 12.47,3.97 12.42,4.44 12.35,4.91 12.26,5.38 12.16,5.85 12.12,6.01 12.05,6.30 11.92,6.75 11.77,7.22 14.07,9.30">
            <param key="origId" value="114_-2"/>
        </lane>
    </edge>
    <edge id=":75_3" function="internal">
        <lane id=":75_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="16.41" width="4.06" shape="-18.15,-4.77 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.04,-8.25 -15.98,-8.39 -13.01,-12.36 -12.77,-12.69 -12.55,-13.04 -12.33,-13.39 -12.13,-13.74 -11.95,-14.11 -11.77,-14.48 -11.61,-14.85 -11.46,-15.24 -11.32,-15.62 -11.20,-16.02 -11.11,-16.33 -11.01,-16.73 -10.92,-17.13 -10.84,-17.54 -10.77,-17.94 -10.72,-18.35 -10.67,-18.78 -10.65,-19.09">
            <param key="origId" value="120_-2"/>
        </lane>
    </edge>
    <edge id=":75_4" function="internal">
        <lane id=":75_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="39.32" width="5.02" shape="-18.15,-4.77 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.03,-8.26 -15.93,-8.39 -15.66,-8.73 -15.29,-9.17 -14.91,-9.59 -14.51,-10.00 -14.10,-10.40 -13.68,-10.79 -13.25,-11.16 -12.80,-11.52 -12.34,-11.86 -11.87,-12.19 -11.39,-12.50 -10.90,-12.80 -10.40,-13.08 -9.89,-13.34 -9.37,-13.59 -8.77,-13.85 -8.23,-14.07 -7.69,-14.26 -7.14,-14.43 -6.59,-14.59 -6.04,-14.72 -5.63,-14.81 -5.45,-14.84 -5.06,-14.91 -4.89,-14.94 -4.34,-15.02 -3.77,-15.08 -3.20,-15.13 -2.63,-15.15 -2.05,-15.16 -1.48,-15.15 -0.91,-15.11 -0.34,-15.07 0.23,-15.00 0.80,-14.91 1.36,-14.81 1.92,-14.68 2.48,-14.54 3.03,-14.39 3.57,-14.21 4.11,-14.02 4.62,-13.82 5.99,-16.64 8.49,-15.29 8.87,-15.19 9.24,-15.10 9.62,-15.02 9.99,-14.95 10.37,-14.89 10.75,-14.84 11.12,-14.80 11.50,-14.77 11.87,-14.75 12.25,-14.73 12.62,-14.72 12.94,-14.72 13.22,-14.74 13.40,-14.76 13.58,-14.79 13.77,-14.82 13.95,-14.86 14.13,-14.89 14.32,-14.93 14.58,-14.99 14.66,-15.01">
            <param key="origId" value="125_-4"/>
        </lane>
    </edge>
    <edge id=":75_5" function="internal">
        <lane id=":75_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.69" length="43.39" width="4.14" shape="-18.15,-4.77 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.03,-8.26 -15.93,-8.39 -15.59,-8.81 -15.22,-9.25 -14.83,-9.67 -14.43,-10.08 -14.02,-10.48 -13.60,-10.86 -13.16,-11.23 -12.71,-11.59 -12.25,-11.93 -11.78,-12.25 -11.30,-12.56 -10.80,-12.85 -10.30,-13.13 -9.79,-13.39 -9.27,-13.64 -8.76,-13.86 -8.23,-14.07 -7.69,-14.26 -7.14,-14.43 -6.59,-14.59 -6.04,-14.72 -5.60,-14.82 -5.05,-14.92 -4.48,-15.00 -3.91,-15.07 -3.34,-15.12 -2.77,-15.15 -2.19,-15.16 -1.62,-15.15 -1.05,-15.12 -0.48,-15.08 0.09,-15.02 0.66,-14.93 1.22,-14.83 1.78,-14.72 2.34,-14.58 2.89,-14.43 3.44,-14.26 3.98,-14.07 4.50,-13.87 4.79,-13.75 5.30,-13.52 5.81,-13.28 6.32,-13.01 6.82,-12.73 7.31,-12.43 7.79,-12.12 8.25,-11.79 8.71,-11.44 9.15,-11.08 9.59,-10.71 10.01,-10.32 10.41,-9.92 10.81,-9.51 11.19,-9.08 11.55,-8.64 11.91,-8.19 12.24,-7.73 12.56,-7.26 12.87,-6.78 13.15,-6.30 13.29,-6.05 13.43,-5.79 13.55,-5.57 13.70,-5.27 13.94,-4.77 14.15,-4.27 14.22,-4.09 14.42,-3.58 14.60,-3.04 14.77,-2.50 14.92,-1.95">
            <param key="origId" value="100_-4"/>
        </lane>
    </edge>
    <edge id=":75_6" function="internal">
        <lane id=":75_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.69" length="11.48" width="4.14" shape="14.92,-1.95 15.05,-1.39 15.16,-0.84 15.26,-0.27 15.34,0.29 15.40,0.85 15.44,1.42 15.46,1.99 15.46,2.56 15.45,3.13 15.41,3.69 15.36,4.26 15.30,4.82 15.21,5.38 15.10,5.94 14.99,6.48 14.93,6.71 14.84,7.05 14.69,7.59 14.52,8.10 14.07,9.30">
            <param key="origId" value="100_-4"/>
        </lane>
    </edge>
    <edge id=":8.3_0" function="internal">
        <lane id=":8.3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.00" width="3.60" shape="-24.88,19.15 -27.47,20.65"/>
    </edge>
    <edge id=":8.38_0" function="internal">
        <lane id=":8.38_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.06" width="4.09" shape="-21.47,17.42 -22.30,17.79 -22.88,18.02 -23.44,18.29 -24.23,18.74"/>
    </edge>
    <edge id=":9#1_0" function="internal">
        <lane id=":9#1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.32" length="2.25" width="3.50" shape="-3.65,-26.36 -4.00,-25.89 -4.04,-25.43 -3.88,-24.93 -3.65,-24.30"/>
    </edge>
    <edge id=":9.12_0" function="internal">
        <lane id=":9.12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.40" length="1.02" width="3.50" shape="-4.42,-26.93 -3.50,-26.49"/>
    </edge>

    <edge id="-0" from="41.0" to="170" priority="1" type="driving" shape="12.16,8.51 12.09,8.67 11.89,9.12 11.67,9.58 11.44,10.02 11.19,10.46 10.93,10.88">
        <lane id="-0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.20" width="4.14" shape="14.02,9.56 13.92,9.73" type="driving">
            <param key="origId" value="0_-4"/>
        </lane>
    </edge>
    <edge id="-1" from="37.1" to="42" priority="1" type="driving" shape="-88.55,67.56 -80.28,60.31 -79.52,59.66 -79.14,59.33 -78.38,58.69 -77.61,58.05 -77.22,57.73 -76.44,57.10 -75.66,56.48 -74.88,55.86 -74.08,55.25 -73.29,54.64 -72.49,54.05 -72.20,53.83">
        <lane id="-1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="21.49" width="3.50" shape="-89.70,66.24 -81.43,58.99 -80.66,58.33 -80.27,58.00 -79.50,57.35 -78.73,56.70 -78.32,56.37 -77.53,55.73 -76.75,55.11 -75.96,54.48 -75.15,53.86 -74.34,53.24 -73.53,52.65 -73.25,52.43" type="driving">
            <param key="origId" value="1_-1"/>
        </lane>
    </edge>
    <edge id="-11" from="33.11" to="75" priority="1" type="driving" shape="-16.31,-3.45 -16.11,-3.90 -15.89,-4.36 -15.66,-4.81 -15.41,-5.24">
        <lane id="-11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.39" shape="-18.24,-4.59 -18.15,-4.77" type="driving">
            <param key="origId" value="11_-4"/>
        </lane>
    </edge>
    <edge id="-12" from="136" to="9.12" priority="1" type="driving" shape="-6.78,-28.92 -6.56,-28.15 -6.43,-27.66 -6.29,-27.18 -6.11,-26.49">
        <lane id="-12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.56" width="3.50" shape="-5.10,-29.40 -4.87,-28.62 -4.74,-28.13 -4.60,-27.64 -4.42,-26.93" type="driving">
            <param key="origId" value="12_-2"/>
        </lane>
    </edge>
    <edge id="-16" from="39.16" to="75" priority="1" type="driving" shape="20.39,-7.30 19.40,-6.65 18.99,-6.37 18.59,-6.07">
        <lane id="-16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.24" width="3.94" shape="20.25,-4.84 20.14,-4.77 18.45,-3.50" type="driving">
            <param key="origId" value="16_-2"/>
        </lane>
    </edge>
    <edge id="-18" from="29.18" to="170" priority="1" type="driving" shape="0.91,27.97 0.87,27.76 0.77,27.27 0.65,26.79 0.52,26.30 0.38,25.82 0.22,25.35 0.10,24.99">
        <lane id="-18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.10" width="3.69" shape="-1.21,26.99 -1.26,26.80 -1.38,26.38 -1.53,25.94 -2.17,24.04" type="driving">
            <param key="origId" value="18_-2"/>
        </lane>
    </edge>
    <edge id="-19" from="24.19" to="56" priority="1" type="driving" shape="220.92,-179.08 73.55,-53.43 72.40,-52.46 71.26,-51.50 70.49,-50.86 69.34,-49.90 68.56,-49.26 67.79,-48.63 67.02,-48.00 66.24,-47.36 65.07,-46.42 63.90,-45.48 63.12,-44.86 59.74,-42.18 58.96,-41.56 58.18,-40.94 57.01,-40.00 55.45,-38.74 54.68,-38.11 52.57,-36.39">
        <lane id="-19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.73" width="3.50" shape="222.06,-177.75 74.69,-52.10 73.53,-51.12 72.38,-50.16 71.61,-49.52 70.46,-48.55 69.67,-47.91 68.90,-47.28 68.13,-46.65 67.34,-46.00 66.17,-45.06 64.99,-44.11 64.21,-43.49 60.83,-40.81 60.05,-40.19 59.27,-39.57 58.11,-38.64 56.55,-37.38 55.79,-36.75 53.68,-35.03" type="driving">
            <param key="origId" value="19_-1"/>
        </lane>
    </edge>
    <edge id="-2" from="3.2" to="42" priority="1" type="driving" shape="-31.56,21.41 -32.79,22.28 -33.60,22.86 -34.42,23.44 -35.23,24.02 -36.04,24.61 -36.85,25.20 -37.65,25.79 -38.86,26.68 -40.07,27.57 -40.87,28.17 -42.07,29.07 -42.87,29.67 -43.65,30.27">
        <lane id="-2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="14.48" width="3.60" shape="-30.50,22.87 -31.75,23.75 -32.56,24.33 -33.38,24.91 -34.17,25.48 -34.98,26.07 -35.78,26.65 -36.58,27.24 -37.79,28.13 -39.00,29.02 -39.79,29.61 -40.99,30.51 -41.78,31.11 -42.19,31.42" type="driving">
            <param key="origId" value="2_-1"/>
        </lane>
    </edge>
    <edge id="-21" from="7.21" to="136" priority="1" type="driving" shape="-46.23,-228.17 -15.91,-65.93 -15.64,-64.46 -15.37,-62.98 -15.20,-62.00 -15.03,-61.01 -14.85,-60.03 -14.60,-58.55 -14.44,-57.56 -14.28,-56.57 -14.03,-55.09">
        <lane id="-21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.11" width="3.50" shape="-41.07,-229.13 -10.75,-66.89 -10.48,-65.41 -10.20,-63.90 -10.03,-62.89 -9.86,-61.93 -9.68,-60.93 -9.42,-59.41 -9.26,-58.40 -9.10,-57.43 -8.85,-55.96" type="driving">
            <param key="origId" value="21_-2"/>
        </lane>
        <lane id="-21_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.11" width="3.50" shape="-44.51,-228.49 -14.19,-66.25 -13.92,-64.78 -13.65,-63.29 -13.48,-62.30 -13.31,-61.32 -13.13,-60.33 -12.87,-58.84 -12.71,-57.84 -12.55,-56.86 -12.30,-55.38" type="driving">
            <param key="origId" value="21_-1"/>
        </lane>
    </edge>
    <edge id="-22" from="22.20" to="159" priority="1" type="driving" shape="4.00,27.36 5.97,40.50 6.26,42.48 6.48,43.96 6.62,44.95 6.82,46.44 7.22,49.34">
        <lane id="-22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="21.70" width="4.05" shape="6.02,27.20 7.97,40.20 8.26,42.18 8.48,43.67 8.62,44.68 8.82,46.17 9.17,48.68" type="driving">
            <param key="origId" value="22_-1"/>
        </lane>
    </edge>
    <edge id="-25" from="26.25" to="39.25" priority="1" type="driving" shape="28.40,-12.95 28.13,-12.68 27.76,-12.34 27.38,-12.02 26.99,-11.70 26.78,-11.54 26.37,-11.24 25.96,-10.95 25.55,-10.67 25.32,-10.52 23.86,-9.56">
        <lane id="-25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="5.73" width="3.50" shape="29.52,-11.60 29.34,-11.41 28.92,-11.03 28.50,-10.67 28.08,-10.33 27.82,-10.13 27.39,-9.82 26.96,-9.51 26.53,-9.22 26.28,-9.06 24.94,-8.18" type="driving">
            <param key="origId" value="25_-2"/>
        </lane>
    </edge>
    <edge id="-26" from="56" to="26.25" priority="1" type="driving" shape="31.28,-15.74 29.96,-14.46 28.40,-12.95">
        <lane id="-26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.85" width="3.50" shape="32.50,-14.48 31.18,-13.20 29.73,-11.80" type="driving">
            <param key="origId" value="26_-2"/>
        </lane>
    </edge>
    <edge id="-29" from="159" to="29.18" priority="1" type="driving" shape="5.25,49.68 4.87,47.92 4.66,46.95 4.36,45.48 3.95,43.52 3.76,42.54 3.56,41.56 3.27,40.09 0.91,27.97">
        <lane id="-29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="20.68" width="3.64" shape="3.47,50.06 3.09,48.30 2.88,47.32 2.58,45.85 2.17,43.88 1.97,42.90 1.77,41.92 1.48,40.44 -0.59,29.79" type="driving">
            <param key="origId" value="29_-1"/>
        </lane>
    </edge>
    <edge id="-30" from="6.30" to="159" priority="1" type="driving" shape="19.18,123.42 17.98,117.01 17.71,115.53 17.53,114.55 17.36,113.57 15.14,101.14 14.97,100.16 14.71,98.68 13.86,93.68">
        <lane id="-30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="30.24" width="3.50" shape="17.46,123.74 16.26,117.33 15.99,115.84 15.81,114.86 15.64,113.88 13.42,101.45 13.25,100.46 12.99,98.98 12.13,93.97" type="driving">
            <param key="origId" value="30_-1"/>
        </lane>
    </edge>
    <edge id="-31#0" from="136" to="31#1" priority="1" type="driving" shape="-1.68,-33.55 -1.59,-33.46">
        <lane id="-31#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="5.22" shape="-0.39,-35.95 -0.25,-35.81" type="driving">
            <param key="origId" value="31_-2"/>
        </lane>
    </edge>
    <edge id="-31#1" from="31#1" to="56" priority="1" type="driving" shape="-0.98,-33.38 -0.77,-32.67 -0.60,-32.51 -0.23,-32.18 0.23,-31.76 0.61,-31.43 0.98,-31.11 1.37,-30.78 1.75,-30.47 2.15,-30.16 2.54,-29.85 2.69,-29.73 3.09,-29.44 3.50,-29.15 3.91,-28.87 4.34,-28.60 4.76,-28.34 5.20,-28.09 5.66,-27.84 6.10,-27.60 6.54,-27.37 6.99,-27.15 7.45,-26.94 7.90,-26.73 8.36,-26.54 8.83,-26.35 9.18,-26.22 9.48,-26.10 9.95,-25.93 10.42,-25.76 10.89,-25.60 11.37,-25.44 11.85,-25.29 12.32,-25.14 12.80,-25.00 13.28,-24.86 13.80,-24.73 14.29,-24.61 14.78,-24.51 15.27,-24.42 15.76,-24.35 16.26,-24.28 16.75,-24.23 17.25,-24.20 17.84,-24.16 18.34,-24.13 18.84,-24.11 19.34,-24.09 19.84,-24.08 20.34,-24.08 20.84,-24.08 21.34,-24.08 21.62,-24.09 22.12,-24.11 22.26,-24.11">
        <lane id="-31#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="22.53" width="5.33" shape="1.69,-34.14 1.84,-33.90 2.00,-33.75 2.36,-33.44 2.71,-33.14 3.07,-32.83 3.41,-32.56 3.80,-32.26 4.20,-31.93 4.28,-31.87 4.64,-31.61 5.02,-31.34 5.37,-31.10 5.75,-30.86 6.12,-30.63 6.49,-30.42 6.93,-30.18 7.36,-29.95 7.74,-29.75 8.13,-29.56 8.57,-29.36 8.97,-29.17 9.37,-29.01 9.80,-28.83 10.14,-28.71 10.42,-28.59 10.86,-28.44 11.30,-28.27 11.74,-28.13 12.19,-27.98 12.65,-27.83 13.10,-27.69 13.55,-27.56 13.97,-27.43 14.44,-27.32 14.87,-27.21 15.29,-27.13 15.70,-27.05 16.13,-26.99 16.58,-26.93 16.96,-26.89 17.42,-26.86 18.01,-26.82 18.47,-26.79 18.95,-26.77 19.42,-26.75 19.87,-26.74 20.34,-26.74 20.84,-26.74 21.31,-26.74 21.52,-26.75 22.04,-26.77 22.26,-26.77" type="driving">
            <param key="origId" value="31_-3"/>
        </lane>
    </edge>
    <edge id="-33" from="170" to="33.11" priority="1" type="driving" shape="-16.83,-2.02 -16.67,-2.49 -16.50,-2.97 -16.31,-3.43">
        <lane id="-33_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.41" shape="-18.25,-4.51 -18.17,-4.70" type="driving">
            <param key="origId" value="33_-4"/>
        </lane>
    </edge>
    <edge id="-35" from="36.35" to="5.35" priority="1" type="driving" shape="-29.15,15.35 -28.74,15.06 -28.33,14.78 -27.92,14.50 -27.50,14.21 -27.09,13.94 -26.67,13.66 -26.25,13.38 -25.85,13.12">
        <lane id="-35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="1.05" width="3.83" shape="-29.00,12.92 -28.57,12.62 -28.13,12.33" type="driving">
            <param key="origId" value="35_-1"/>
        </lane>
    </edge>
    <edge id="-36" from="40.36" to="36.35" priority="1" type="driving" shape="-32.04,17.40 -31.65,17.09 -31.24,16.79 -30.78,16.47 -30.37,16.20 -29.95,15.91 -29.54,15.63 -29.15,15.35">
        <lane id="-36_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.93" width="3.74" shape="-33.09,15.85 -32.78,15.60 -32.33,15.27 -31.83,14.92 -31.53,14.72" type="driving">
            <param key="origId" value="36_-1"/>
        </lane>
    </edge>
    <edge id="-39" from="39.25" to="39.16" priority="1" type="driving">
        <lane id="-39_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.49" width="3.50" shape="24.69,-8.01 22.60,-6.65" type="driving">
            <param key="origId" value="39_-2"/>
        </lane>
    </edge>
    <edge id="-41" from="75" to="41.0" priority="1" type="driving" shape="12.51,7.58 12.34,8.05 12.15,8.52">
        <lane id="-41_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.25" width="4.14" shape="14.07,9.30 13.97,9.53" type="driving">
            <param key="origId" value="41_-4"/>
        </lane>
    </edge>
    <edge id="-5" from="5.35" to="170" priority="1" type="driving" shape="-25.85,13.12 -25.50,12.89 -25.08,12.62 -24.67,12.33 -24.26,12.04 -23.86,11.75 -23.46,11.44 -23.07,11.13">
        <lane id="-5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.26" width="4.08" shape="-25.78,10.62 -25.45,10.38 -25.08,10.12 -24.72,9.84 -23.20,8.63" type="driving">
            <param key="origId" value="5_-1"/>
        </lane>
    </edge>
    <edge id="-9#0" from="9.12" to="9#1" priority="1" type="driving" shape="-6.11,-26.49 -6.32,-26.30">
        <lane id="-9#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="3.50" shape="-3.50,-26.49 -3.65,-26.36" type="driving">
            <param key="origId" value="9_-1"/>
        </lane>
    </edge>
    <edge id="-9#1" from="9#1" to="75" priority="1" type="driving" shape="-5.84,-26.13 -5.94,-25.86 -5.85,-25.53 -5.71,-25.05 -5.57,-24.57 -5.42,-24.09 -5.26,-23.61 -5.11,-23.14 -4.94,-22.67 -4.78,-22.20 -4.60,-21.73 -4.43,-21.26 -4.25,-20.79 -4.06,-20.33 -3.89,-19.91">
        <lane id="-9#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="5.87" width="3.50" shape="-3.65,-24.30 -3.60,-24.15 -3.45,-23.70 -3.29,-23.25 -3.13,-22.80 -2.96,-22.34 -2.79,-21.87 -2.62,-21.44 -2.44,-20.99 -1.56,-18.81" type="driving">
            <param key="origId" value="9_-2"/>
        </lane>
    </edge>
    <edge id="1" from="42" to="37.1" priority="1" type="driving" shape="-72.20,53.83 -72.49,54.05 -73.29,54.64 -74.08,55.25 -74.88,55.86 -75.66,56.48 -76.44,57.10 -77.22,57.73 -77.61,58.05 -78.38,58.69 -79.14,59.33 -79.52,59.66 -80.28,60.31 -88.55,67.56">
        <lane id="1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="21.19" width="4.86" shape="-70.73,55.76 -71.04,56.00 -71.83,56.58 -72.60,57.18 -73.39,57.78 -74.15,58.38 -74.92,59.00 -75.69,59.62 -76.06,59.92 -76.82,60.55 -77.57,61.18 -77.94,61.50 -78.69,62.15 -86.95,69.39" type="driving">
            <param key="origId" value="1_1"/>
        </lane>
    </edge>
    <edge id="13#0" from="13#1" to="34.13" priority="1" type="driving" shape="-8.48,-22.01 -8.84,-22.19">
        <lane id="13#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.02" shape="-10.67,-20.86 -10.84,-20.95" type="driving">
            <param key="origId" value="13_1"/>
        </lane>
    </edge>
    <edge id="13#1" from="75" to="13#1" priority="1" type="driving" shape="-8.46,-19.15 -8.48,-19.65 -8.52,-20.15 -8.58,-20.64 -8.65,-21.14 -8.70,-21.56">
        <lane id="13#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.06" shape="-10.45,-18.16 -10.46,-18.36" type="driving">
            <param key="origId" value="13_2"/>
        </lane>
    </edge>
    <edge id="19" from="56" to="24.19" priority="1" type="driving" shape="52.57,-36.39 54.68,-38.11 55.45,-38.74 57.01,-40.00 58.18,-40.94 58.96,-41.56 59.74,-42.18 63.12,-44.86 63.90,-45.48 65.07,-46.42 66.24,-47.36 67.02,-48.00 67.79,-48.63 68.56,-49.26 69.34,-49.90 70.49,-50.86 71.26,-51.50 72.40,-52.46 73.55,-53.43 220.92,-179.08">
        <lane id="19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.60" width="3.70" shape="48.71,-41.12 50.82,-42.84 51.61,-43.48 53.18,-44.75 54.37,-45.70 55.16,-46.34 55.95,-46.96 59.33,-49.64 60.09,-50.24 61.25,-51.18 62.40,-52.10 63.15,-52.72 63.93,-53.35 64.69,-53.98 65.45,-54.60 66.58,-55.55 67.34,-56.18 68.47,-57.13 69.60,-58.08 216.96,-183.72" type="driving">
            <param key="origId" value="19_2"/>
        </lane>
        <lane id="19_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="220.60" width="4.25" shape="51.23,-38.04 53.34,-39.76 54.11,-40.39 55.68,-41.66 56.85,-42.60 57.64,-43.22 58.42,-43.85 61.80,-46.53 62.57,-47.14 63.74,-48.08 64.90,-49.01 65.67,-49.64 66.44,-50.28 67.21,-50.90 67.98,-51.54 69.13,-52.49 69.89,-53.13 71.03,-54.09 72.17,-55.05 219.54,-180.70" type="driving">
            <param key="origId" value="19_1"/>
        </lane>
    </edge>
    <edge id="20" from="170" to="22.20" priority="1" type="driving" shape="3.68,24.32 3.70,24.82 3.73,25.32 3.78,25.82 3.84,26.32 4.00,27.36">
        <lane id="20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="2.69" width="4.05" shape="5.70,24.23 5.72,24.72 5.75,25.16 5.79,25.60 5.84,26.03 5.98,26.91" type="driving">
            <param key="origId" value="20_2"/>
        </lane>
    </edge>
    <edge id="21" from="136" to="7.21" priority="1" type="driving" shape="-14.03,-55.09 -14.28,-56.57 -14.44,-57.56 -14.60,-58.55 -14.85,-60.03 -15.03,-61.01 -15.20,-62.00 -15.37,-62.98 -15.64,-64.46 -15.91,-65.93 -46.23,-228.17">
        <lane id="21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="176.02" width="3.50" shape="-15.76,-54.80 -16.01,-56.28 -16.17,-57.28 -16.33,-58.26 -16.57,-59.73 -16.75,-60.70 -16.92,-61.70 -17.09,-62.67 -17.36,-64.14 -17.63,-65.61 -47.95,-227.85" type="driving">
            <param key="origId" value="21_1"/>
        </lane>
    </edge>
    <edge id="23" from="75" to="27.23" priority="1" type="driving" shape="16.52,-9.52 16.64,-9.57 17.10,-9.75 17.55,-9.96 18.00,-10.20 18.55,-10.51">
        <lane id="23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.17" width="5.02" shape="15.51,-11.82 15.67,-11.89" type="driving">
            <param key="origId" value="23_1"/>
        </lane>
    </edge>
    <edge id="27" from="27.23" to="28.27" priority="1" type="driving" shape="18.38,-10.99 18.81,-11.24 19.31,-11.53 19.86,-11.65 20.29,-11.83 20.75,-12.02 21.20,-12.22 21.62,-12.44 22.03,-12.70">
        <lane id="27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="4.42" shape="18.66,-13.50 18.84,-13.59" type="driving">
            <param key="origId" value="27_2"/>
        </lane>
    </edge>
    <edge id="28" from="28.27" to="56" priority="1" type="driving" shape="22.01,-12.69 24.04,-14.11 24.44,-14.40 24.85,-14.69 25.26,-14.98 25.90,-15.45 26.30,-15.75">
        <lane id="28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="6.75" width="4.13" shape="22.07,-15.25 22.85,-15.80 23.24,-16.08 23.66,-16.37 24.05,-16.65 24.67,-17.11 27.52,-19.24" type="driving">
            <param key="origId" value="28_2"/>
        </lane>
    </edge>
    <edge id="3" from="8.3" to="3.2" priority="1" type="driving" shape="-27.33,18.33 -27.85,18.70 -28.26,18.99 -28.66,19.29 -29.07,19.58 -29.91,20.21 -30.31,20.51 -30.71,20.80 -31.12,21.09 -31.53,21.38">
        <lane id="3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.73" width="3.60" shape="-27.47,20.65 -27.60,20.75 -28.00,21.03 -28.83,21.65 -29.24,21.96 -29.66,22.27 -30.08,22.56 -30.49,22.85" type="driving">
            <param key="origId" value="3_1"/>
        </lane>
    </edge>
    <edge id="30" from="159" to="6.30" priority="1" type="driving" shape="13.86,93.68 14.71,98.68 14.97,100.16 15.14,101.14 17.36,113.57 17.53,114.55 17.71,115.53 17.98,117.01 19.18,123.42">
        <lane id="30_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="30.18" width="3.50" shape="15.59,93.39 16.43,98.38 16.69,99.86 16.86,100.83 19.08,113.26 19.25,114.24 19.43,115.22 19.70,116.69 20.90,123.10" type="driving">
            <param key="origId" value="30_1"/>
        </lane>
    </edge>
    <edge id="34" from="34.13" to="4.34" priority="1" type="driving" shape="-8.84,-22.19 -9.13,-23.84 -9.60,-26.54 -9.78,-27.60">
        <lane id="34_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="3.33" width="3.50" shape="-10.91,-23.87 -11.32,-26.24 -11.48,-27.16" type="driving">
            <param key="origId" value="34_2"/>
        </lane>
    </edge>
    <edge id="38" from="170" to="8.38" priority="1" type="driving" shape="-21.09,14.86 -21.29,14.93 -21.75,15.13 -22.21,15.33 -22.66,15.54 -23.11,15.76 -23.55,15.99 -23.99,16.23">
        <lane id="38_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="1.21" width="4.42" shape="-20.36,16.95 -20.87,17.16 -21.30,17.34 -21.47,17.42" type="driving">
            <param key="origId" value="38_1"/>
        </lane>
    </edge>
    <edge id="4" from="4.34" to="136" priority="1" type="driving" shape="-9.78,-27.60 -9.91,-28.35 -10.16,-29.83">
        <lane id="4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.20" width="3.50" shape="-11.68,-28.32 -11.71,-28.52" type="driving">
            <param key="origId" value="4_2"/>
        </lane>
    </edge>
    <edge id="40" from="42" to="40.36" priority="1" type="driving" shape="-44.95,28.75 -44.08,27.93 -43.35,27.24 -42.99,26.90 -42.25,26.22 -41.52,25.55 -40.78,24.88 -40.40,24.54 -39.66,23.88 -38.91,23.21 -38.53,22.88 -37.78,22.22 -37.40,21.90 -36.65,21.24 -36.27,20.92 -35.51,20.27 -35.12,19.95 -34.36,19.31 -33.59,18.67 -32.82,18.03 -32.04,17.40">
        <lane id="40_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="17.20" width="3.74" shape="-46.23,27.39 -45.36,26.57 -44.64,25.88 -44.26,25.53 -43.52,24.84 -42.78,24.17 -42.03,23.49 -41.65,23.14 -40.91,22.48 -40.15,21.81 -39.76,21.47 -39.01,20.81 -38.63,20.49 -37.88,19.83 -37.48,19.49 -36.72,18.84 -36.32,18.51 -35.56,17.87 -34.79,17.23 -34.01,16.58 -33.33,16.03" type="driving">
            <param key="origId" value="40_1"/>
        </lane>
    </edge>
    <edge id="8" from="8.38" to="8.3" priority="1" type="driving" shape="-24.01,16.24 -24.38,16.45 -24.81,16.70 -25.24,16.96 -25.66,17.22 -26.08,17.49 -26.50,17.77 -26.92,18.05 -27.33,18.33">
        <lane id="8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="17.88" length="0.77" width="4.09" shape="-24.23,18.74 -24.57,18.95 -24.88,19.15" type="driving">
            <param key="origId" value="8_1"/>
        </lane>
    </edge>

    <junction id="13#1" type="priority" x="-8.51" y="-22.03" incLanes="13#1_0" intLanes=":13#1_0_0" shape="-12.46,-17.39 -8.41,-17.88 -12.67,-24.11 -14.47,-20.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="136" type="priority" x="-7.85" y="-42.29" incLanes="4_0 -21_0 -21_1" intLanes=":136_0_0 :136_1_0" shape="-13.24,-27.08 -3.41,-29.88 -3.97,-32.08 -4.18,-33.65 -4.06,-34.58 -3.60,-34.87 -2.81,-34.53 -1.68,-33.55 2.01,-37.24 -1.14,-40.52 -3.28,-43.17 -4.70,-45.64 -5.64,-48.36 -6.36,-51.75 -7.13,-56.26 -17.48,-54.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="159" type="priority" x="9.55" y="71.51" incLanes="-30_0 -22_0" intLanes=":159_0_0 :159_1_0" shape="10.41,94.27 17.31,93.09 11.18,48.40 1.69,50.45">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="170" type="priority" x="-6.06" y="11.48" incLanes="-18_0 -0_0 -5_0" intLanes=":170_0_0 :170_1_0 :170_4_0 :170_3_0" shape="-3.92,24.62 7.72,24.16 16.34,9.28 -21.00,-3.44 -21.58,-1.09 -21.73,0.83 -21.78,2.46 -22.04,3.95 -22.83,5.42 -24.47,7.03 -19.51,18.99 -15.73,17.76 -12.42,17.39 -9.59,17.90 -7.23,19.27 -5.33,21.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="1000" foes="1100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="1"/>
        <request index="3" response="0000" foes="0110" cont="0"/>
    </junction>
    <junction id="22.20" type="priority" x="4.00" y="27.36" incLanes="20_0" intLanes=":22.20_0_0" shape="4.02,27.50 8.02,26.90 7.98,26.60 3.98,27.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="24.19" type="priority" x="220.92" y="-179.08" incLanes="19_0 19_1" intLanes=":24.19_0_0" shape="220.92,-179.08 215.76,-185.13 220.92,-179.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26.25" type="priority" x="28.40" y="-12.95" incLanes="-26_0" intLanes=":26.25_0_0" shape="30.95,-10.55 28.51,-13.06 28.29,-12.84 30.76,-10.36">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27.23" type="priority" x="18.55" y="-10.51" incLanes="23_0" intLanes=":27.23_0_0" shape="19.69,-11.61 17.42,-15.55 16.48,-15.01 16.14,-14.83 15.79,-14.67 15.37,-14.48 14.77,-14.23 17.26,-9.82 18.17,-10.50 18.43,-10.84 18.71,-11.15 19.09,-11.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="28.27" type="priority" x="22.01" y="-12.69" incLanes="27_0" intLanes=":28.27_0_0" shape="23.26,-13.56 20.89,-16.94 19.99,-16.36 19.65,-16.20 19.29,-16.07 18.85,-15.96 18.24,-15.83 20.68,-11.99 21.73,-12.48 22.06,-12.68 22.37,-12.91 22.75,-13.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="29.18" type="priority" x="0.91" y="27.97" incLanes="-29_0" intLanes=":29.18_0_0" shape="-2.38,30.13 1.20,29.44 0.58,26.51 -3.06,27.21 -2.75,28.33 -2.66,28.70 -2.58,29.07">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3.2" type="priority" x="-31.56" y="21.41" incLanes="3_0" intLanes=":3.2_0_0" shape="-29.45,24.32 -31.53,21.38 -29.46,24.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="31#1" type="priority" x="-1.94" y="-33.11" incLanes="-31#0_0" intLanes=":31#1_0_0" shape="-0.13,-32.15 4.43,-35.17 1.04,-38.21 -2.65,-34.52">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="33.11" type="priority" x="-16.31" y="-3.45" incLanes="-33_0" intLanes=":33.11_0_0" shape="-15.69,-4.75 -19.71,-6.54 -20.21,-5.54 -20.38,-5.18 -20.52,-4.81 -20.68,-4.37 -20.89,-3.76 -16.81,-2.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34.13" type="priority" x="-8.84" y="-22.19" incLanes="13#0_0" intLanes=":34.13_0_0" shape="-8.84,-17.69 -7.04,-21.29 -9.19,-24.17 -12.64,-23.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="36.35" type="priority" x="-29.15" y="15.35" incLanes="-36_0" intLanes=":36.35_0_0" shape="-27.92,14.50 -30.14,11.37 -32.56,13.16 -30.37,16.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="37.1" type="priority" x="-88.55" y="67.56" incLanes="1_0" intLanes=":37.1_0_0" shape="-88.55,67.56 -85.35,71.21 -88.55,67.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="39.16" type="priority" x="20.39" y="-7.30" incLanes="-39_0" intLanes=":39.16_0_0" shape="23.56,-5.19 21.65,-8.12 19.14,-6.47 21.30,-3.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="39.25" type="priority" x="23.86" y="-9.56" incLanes="-25_0" intLanes=":39.25_0_0" shape="25.90,-6.72 23.98,-9.64 23.74,-9.48 25.65,-6.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4.34" type="priority" x="-9.78" y="-27.60" incLanes="34_0" intLanes=":4.34_0_0" shape="-13.21,-26.86 -9.75,-27.45 -9.81,-27.75 -13.25,-27.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="40.36" type="priority" x="-32.04" y="17.40" incLanes="40_0" intLanes=":40.36_0_0" shape="-31.93,17.31 -34.26,14.38 -34.50,14.58 -32.15,17.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="41.0" type="priority" x="12.15" y="8.52" incLanes="-41_0" intLanes=":41.0_0_0" shape="16.50,8.71 12.66,7.16 11.54,9.83 15.34,11.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="42" type="priority" x="-57.93" y="41.29" incLanes="-2_0 -1_0" intLanes=":42_0_0 :42_1_0" shape="-41.09,32.85 -47.52,26.03 -53.12,31.47 -57.15,35.64 -60.44,39.09 -63.84,42.42 -68.19,46.21 -74.31,51.04 -69.26,57.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="5.35" type="priority" x="-25.85" y="13.12" incLanes="-35_0" intLanes=":5.35_0_0" shape="-24.60,12.28 -26.84,8.87 -29.19,10.74 -27.10,13.95">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="56" type="priority" x="37.42" y="-27.71" incLanes="-19_0 -31#1_0 28_0" intLanes=":56_0_0 :56_1_0 :56_2_0 :56_3_0" shape="54.78,-33.68 47.55,-42.55 42.83,-38.46 39.24,-35.18 36.10,-32.67 32.68,-30.89 28.30,-29.83 22.24,-29.44 22.28,-24.11 24.69,-24.02 26.41,-23.76 27.43,-23.31 27.75,-22.69 27.36,-21.88 26.28,-20.89 33.72,-13.23">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="1001" foes="1001" cont="0"/>
        <request index="3" response="0000" foes="0100" cont="0"/>
    </junction>
    <junction id="6.30" type="priority" x="19.18" y="123.42" incLanes="30_0" intLanes=":6.30_0_0" shape="19.18,123.42 22.62,122.78 19.18,123.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="7.21" type="priority" x="-46.23" y="-228.17" incLanes="21_0" intLanes=":7.21_0_0" shape="-46.23,-228.17 -49.67,-227.53 -46.23,-228.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="75" type="priority" x="1.54" y="-6.16" incLanes="-16_0 -9#1_0 -11_0" intLanes=":75_0_0 :75_1_0 :75_2_0 :75_3_0 :75_4_0 :75_6_0" shape="19.64,-1.92 14.59,-14.16 11.24,-13.09 8.26,-12.81 5.66,-13.30 3.42,-14.58 1.56,-16.63 0.06,-19.47 -12.52,-18.99 -20.66,-4.47 16.40,8.99 17.00,6.56 17.09,4.54 17.04,2.81 17.21,1.24 17.96,-0.30">
        <request index="0" response="000000" foes="100100" cont="0"/>
        <request index="1" response="010000" foes="010000" cont="0"/>
        <request index="2" response="010001" foes="110001" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="8.3" type="priority" x="-27.33" y="18.33" incLanes="8_0" intLanes=":8.3_0_0" shape="-23.77,20.87 -26.08,17.49 -28.56,19.21 -26.47,22.15 -25.57,21.66 -25.20,21.54 -24.83,21.42 -24.39,21.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8.38" type="priority" x="-23.99" y="16.23" incLanes="38_0" intLanes=":8.38_0_0" shape="-20.54,19.43 -22.66,15.54 -23.64,16.01 -23.98,16.19 -24.31,16.39 -24.71,16.63 -25.30,17.00 -23.28,20.56 -22.31,20.06 -21.94,19.94 -21.57,19.83 -21.12,19.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9#1" type="priority" x="-6.31" y="-26.31" incLanes="-9#0_0" intLanes=":9#1_0_0" shape="-1.04,-26.36 -3.38,-28.96 -5.31,-23.75 -1.67,-23.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="9.12" type="priority" x="-6.11" y="-26.49" incLanes="-12_0" intLanes=":9.12_0_0" shape="-2.72,-27.37 -6.11,-26.49 -3.76,-23.89 -2.95,-24.91 -2.71,-25.48 -2.60,-26.07 -2.60,-26.71">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":170_4_0" type="internal" x="-18.99" y="7.77" incLanes=":170_2_0 -18_0 -5_0" intLanes=":170_1_0 :170_3_0"/>
    <junction id=":75_6_0" type="internal" x="14.92" y="-1.95" incLanes=":75_5_0 -16_0 -9#1_0" intLanes=":75_0_0 :75_2_0"/>

    <connection from="-0" to="-33" fromLane="0" toLane="0" shape="12.63,12.10 12.34,12.55 12.01,13.01 11.67,13.47 11.33,13.90 11.22,14.02 10.94,14.35 10.56,14.77 10.16,15.18 9.75,15.57 9.32,15.95 8.89,16.32 8.44,16.68 7.98,17.01 7.51,17.34 7.02,17.65 6.53,17.94 6.03,18.21 5.52,18.47 5.00,18.71 4.58,18.89 4.06,19.10 3.53,19.30 2.98,19.47 2.43,19.64 1.90,19.77 1.74,19.81 1.31,19.90 0.76,20.01 0.37,20.07 0.17,20.10 -0.36,20.16 -0.52,20.17 -0.96,20.21 -1.53,20.24 -2.10,20.25 -2.67,20.24 -3.25,20.21 -3.82,20.16 -4.39,20.10 -4.96,20.02 -5.52,19.91 -6.08,19.79 -6.64,19.65 -7.19,19.50 -7.74,19.32 -8.33,19.11 -8.65,18.99 -8.94,18.87 -9.07,18.81 -9.39,18.46 -9.90,18.22 -10.41,17.96 -10.89,17.70 -11.02,17.62 -11.40,17.40 -11.88,17.10 -12.35,16.78 -12.81,16.44 -13.26,16.09 -13.70,15.73 -14.12,15.35 -14.54,14.96 -14.94,14.56 -15.33,14.14 -15.70,13.71 -16.07,13.27 -16.41,12.82 -16.74,12.35 -17.06,11.87 -17.36,11.39 -17.64,10.91 -17.72,10.76 -17.84,10.54 -17.93,10.37 -18.17,9.87 -18.39,9.37 -18.47,9.19 -18.67,8.69 -18.86,8.15 -19.04,7.60 -19.20,7.05 -19.34,6.49 -19.46,5.93 -19.56,5.37 -19.65,4.80 -19.71,4.23 -19.76,3.66 -19.78,3.08 -19.79,2.51 -19.78,1.94 -19.75,1.36 -19.71,0.79 -19.64,0.22 -19.56,-0.35 -19.45,-0.91 -19.33,-1.47 -19.20,-2.03 -19.05,-2.55 -19.01,-2.69" via=":170_2_0" dir="t" state="m">
        <param key="origId" value="255_-4"/>
    </connection>
    <connection from="-1" to="40" fromLane="0" toLane="0" shape="-73.27,52.44 -73.05,52.27 -72.87,52.14 -72.48,51.84 -72.09,51.53 -71.71,51.23 -71.32,50.92 -70.94,50.62 -70.56,50.31 -70.17,50.00 -69.79,49.68 -69.42,49.37 -69.04,49.05 -68.66,48.74 -68.29,48.42 -67.92,48.09 -67.55,47.77 -67.18,47.45 -66.81,47.12 -66.44,46.79 -65.22,45.69 -64.48,45.02 -63.75,44.35 -63.01,43.68 -62.28,43.00 -61.55,42.32 -60.82,41.64 -60.13,40.99 -59.77,40.65 -58.68,39.63 -57.96,38.94 -56.88,37.91 -55.81,36.87 -55.09,36.18 -54.38,35.48 -53.67,34.78 -52.96,34.09 -52.25,33.39 -51.19,32.33 -49.11,30.25 -48.39,29.54 -47.67,28.83 -47.31,28.48 -46.59,27.78 -46.22,27.43" via=":42_1_0" dir="s" state="M">
        <param key="origId" value="49_-1"/>
    </connection>
    <connection from="-11" to="13#1" fromLane="0" toLane="0" shape="-17.27,-6.41 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.04,-8.25 -15.98,-8.39 -13.01,-12.36 -12.77,-12.69 -12.55,-13.04 -12.33,-13.39 -12.13,-13.74 -11.95,-14.11 -11.77,-14.48 -11.61,-14.85 -11.46,-15.24 -11.32,-15.62 -11.20,-16.02 -11.11,-16.33 -11.01,-16.73 -10.92,-17.13 -10.84,-17.54 -10.77,-17.94 -10.72,-18.35 -10.67,-18.78 -10.65,-19.09" via=":75_3_0" dir="R" state="M">
        <param key="origId" value="120_-2"/>
    </connection>
    <connection from="-11" to="23" fromLane="0" toLane="0" shape="-17.27,-6.41 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.03,-8.26 -15.93,-8.39 -15.66,-8.73 -15.29,-9.17 -14.91,-9.59 -14.51,-10.00 -14.10,-10.40 -13.68,-10.79 -13.25,-11.16 -12.80,-11.52 -12.34,-11.86 -11.87,-12.19 -11.39,-12.50 -10.90,-12.80 -10.40,-13.08 -9.89,-13.34 -9.37,-13.59 -8.77,-13.85 -8.23,-14.07 -7.69,-14.26 -7.14,-14.43 -6.59,-14.59 -6.04,-14.72 -5.63,-14.81 -5.45,-14.84 -5.06,-14.91 -4.89,-14.94 -4.34,-15.02 -3.77,-15.08 -3.20,-15.13 -2.63,-15.15 -2.05,-15.16 -1.48,-15.15 -0.91,-15.11 -0.34,-15.07 0.23,-15.00 0.80,-14.91 1.36,-14.81 1.92,-14.68 2.48,-14.54 3.03,-14.39 3.57,-14.21 4.11,-14.02 4.62,-13.82 5.99,-16.64 8.49,-15.29 8.87,-15.19 9.24,-15.10 9.62,-15.02 9.99,-14.95 10.37,-14.89 10.75,-14.84 11.12,-14.80 11.50,-14.77 11.87,-14.75 12.25,-14.73 12.62,-14.72 12.94,-14.72 13.22,-14.74 13.40,-14.76 13.58,-14.79 13.77,-14.82 13.95,-14.86 14.13,-14.89 14.32,-14.93 14.58,-14.99 14.66,-15.01" via=":75_4_0" dir="s" state="M">
        <param key="origId" value="125_-4"/>
    </connection>
    <connection from="-11" to="-41" fromLane="0" toLane="0" shape="-17.27,-6.41 -17.00,-6.87 -16.69,-7.35 -16.36,-7.82 -16.03,-8.26 -15.93,-8.39 -15.59,-8.81 -15.22,-9.25 -14.83,-9.67 -14.43,-10.08 -14.02,-10.48 -13.60,-10.86 -13.16,-11.23 -12.71,-11.59 -12.25,-11.93 -11.78,-12.25 -11.30,-12.56 -10.80,-12.85 -10.30,-13.13 -9.79,-13.39 -9.27,-13.64 -8.76,-13.86 -8.23,-14.07 -7.69,-14.26 -7.14,-14.43 -6.59,-14.59 -6.04,-14.72 -5.60,-14.82 -5.05,-14.92 -4.48,-15.00 -3.91,-15.07 -3.34,-15.12 -2.77,-15.15 -2.19,-15.16 -1.62,-15.15 -1.05,-15.12 -0.48,-15.08 0.09,-15.02 0.66,-14.93 1.22,-14.83 1.78,-14.72 2.34,-14.58 2.89,-14.43 3.44,-14.26 3.98,-14.07 4.50,-13.87 4.79,-13.75 5.30,-13.52 5.81,-13.28 6.32,-13.01 6.82,-12.73 7.31,-12.43 7.79,-12.12 8.25,-11.79 8.71,-11.44 9.15,-11.08 9.59,-10.71 10.01,-10.32 10.41,-9.92 10.81,-9.51 11.19,-9.08 11.55,-8.64 11.91,-8.19 12.24,-7.73 12.56,-7.26 12.87,-6.78 13.15,-6.30 13.29,-6.05 13.43,-5.79 13.55,-5.57 13.70,-5.27 13.94,-4.77 14.15,-4.27 14.22,-4.09 14.42,-3.58 14.60,-3.04 14.77,-2.50 14.92,-1.95 15.05,-1.39 15.16,-0.84 15.26,-0.27 15.34,0.29 15.40,0.85 15.44,1.42 15.46,1.99 15.46,2.56 15.45,3.13 15.41,3.69 15.36,4.26 15.30,4.82 15.21,5.38 15.10,5.94 14.99,6.48 14.93,6.71 14.84,7.05 14.69,7.59 14.52,8.10 14.47,8.25" via=":75_5_0" dir="t" state="m">
        <param key="origId" value="100_-4"/>
    </connection>
    <connection from="-12" to="-9#0" fromLane="0" toLane="0" via=":9.12_0_0" dir="l" state="M"/>
    <connection from="-16" to="-41" fromLane="0" toLane="0" shape="19.87,-4.44 19.53,-4.14 19.25,-3.86 18.97,-3.56 18.70,-3.26 18.45,-2.94 18.21,-2.62 17.98,-2.28 17.80,-1.98 17.58,-1.60 17.37,-1.22 17.18,-0.83 16.99,-0.43 16.81,-0.03 16.65,0.37 16.50,0.78 16.36,1.19 16.23,1.61 16.11,2.03 14.93,6.70 14.79,7.25 14.63,7.79 14.48,8.23" via=":75_0_0" dir="s" state="M">
        <param key="origId" value="77_-2"/>
    </connection>
    <connection from="-18" to="38" fromLane="0" toLane="0" shape="-1.73,25.69 -1.92,25.26 -2.12,24.86 -2.33,24.47 -2.54,24.08 -2.77,23.70 -3.01,23.33 -3.27,22.96 -3.40,22.77 -3.66,22.43 -3.92,22.13 -4.18,21.84 -4.46,21.56 -4.75,21.29 -5.05,21.04 -5.36,20.80 -5.67,20.57 -6.00,20.35 -6.33,20.14 -6.67,19.95 -7.01,19.77 -7.36,19.60 -8.94,18.85 -9.07,18.79 -9.55,18.58 -9.99,18.37 -10.50,18.11 -13.26,17.04 -13.59,16.92 -13.91,16.81 -14.23,16.72 -14.56,16.64 -14.89,16.57 -15.22,16.52 -15.55,16.48 -15.88,16.46 -16.21,16.45 -16.55,16.45 -16.88,16.47 -17.24,16.51 -17.49,16.55 -17.78,16.60 -18.23,16.69 -18.67,16.78 -19.10,16.87 -19.54,16.97 -19.98,17.09 -20.21,17.15" via=":170_0_0" dir="r" state="M">
        <param key="origId" value="235_-1"/>
    </connection>
    <connection from="-18" to="-33" fromLane="0" toLane="0" shape="-1.75,25.70 -1.94,25.27 -2.14,24.87 -2.34,24.47 -2.56,24.09 -2.79,23.71 -3.03,23.34 -3.29,22.96 -3.42,22.78 -3.68,22.44 -3.93,22.14 -4.20,21.85 -4.48,21.57 -4.77,21.30 -5.07,21.05 -5.37,20.81 -5.69,20.58 -6.01,20.36 -6.34,20.16 -6.68,19.96 -7.03,19.78 -7.38,19.61 -8.94,18.87 -8.01,16.39 -8.17,15.82 -8.60,15.62 -9.02,15.40 -9.44,15.16 -9.51,15.12 -9.84,14.92 -10.24,14.66 -10.63,14.39 -11.01,14.11 -11.38,13.81 -11.74,13.51 -12.09,13.19 -12.43,12.86 -12.76,12.52 -13.07,12.17 -13.38,11.81 -13.67,11.43 -13.96,11.05 -14.23,10.66 -14.48,10.27 -14.73,9.86 -14.96,9.44 -15.00,9.36 -15.12,9.13 -15.17,9.03 -15.38,8.60 -15.57,8.16 -15.61,8.07 -15.78,7.62 -15.94,7.17 -16.08,6.72 -16.21,6.26 -16.33,5.80 -16.42,5.34 -16.51,4.87 -16.57,4.40 -16.63,3.93 -16.67,3.46 -16.69,2.99 -16.69,2.52 -16.69,2.04 -16.66,1.57 -16.62,1.10 -16.57,0.63 -16.50,0.16 -16.42,-0.31 -16.32,-0.77 -16.20,-1.23 -16.07,-1.70 -16.04,-1.78" via=":170_1_0" dir="s" state="m">
        <param key="origId" value="386_-2"/>
    </connection>
    <connection from="-19" to="-26" fromLane="0" toLane="0" shape="53.84,-34.84 52.22,-33.51 51.84,-33.20 51.47,-32.89 51.09,-32.58 50.72,-32.26 50.36,-31.94 49.99,-31.62 49.62,-31.30 49.26,-30.97 48.90,-30.65 48.53,-30.32 48.17,-29.99 47.82,-29.66 47.46,-29.33 47.10,-28.99 46.75,-28.66 46.40,-28.32 46.05,-27.98 45.70,-27.64 43.69,-25.64 42.26,-24.23 41.18,-23.18 40.46,-22.47 38.17,-20.92 35.60,-20.48 34.90,-19.76 34.21,-19.04 33.49,-18.29 33.14,-17.93 32.79,-17.58 32.44,-17.22 32.09,-16.87 31.73,-16.52 31.11,-15.92" via=":56_0_0" dir="s" state="M">
        <param key="origId" value="59_-1"/>
    </connection>
    <connection from="-2" to="1" fromLane="0" toLane="0" shape="-42.42,31.89 -43.19,32.52 -43.96,33.15 -45.12,34.09 -45.89,34.73 -46.66,35.36 -47.38,35.97 -48.53,36.93 -49.29,37.57 -50.04,38.21 -50.80,38.85 -51.93,39.83 -52.68,40.47 -53.43,41.13 -54.17,41.78 -55.29,42.76 -56.41,43.74 -57.15,44.40 -57.89,45.06 -58.26,45.39 -59.00,46.05 -60.11,47.04 -61.22,48.04 -61.96,48.70 -62.70,49.36 -63.43,50.02 -63.81,50.36 -64.20,50.70 -64.58,51.04 -64.97,51.37 -65.36,51.71 -65.75,52.04 -66.14,52.37 -66.53,52.69 -66.93,53.02 -67.32,53.34 -67.72,53.66 -68.12,53.98 -68.52,54.30 -68.93,54.62 -69.33,54.93 -69.74,55.24 -70.15,55.55 -70.40,55.74 -70.55,55.85" via=":42_0_0" dir="s" state="M">
        <param key="origId" value="43_-1"/>
    </connection>
    <connection from="-21" to="-12" fromLane="1" toLane="0" shape="-12.30,-55.34 -12.14,-54.35 -11.97,-53.26 -12.07,-50.66 -13.47,-49.93 -13.38,-49.43 -13.28,-48.94 -13.18,-48.44 -13.06,-47.95 -12.94,-47.46 -12.80,-46.98 -12.66,-46.49 -12.51,-46.01 -12.36,-45.53 -12.19,-45.06 -12.02,-44.58 -11.90,-44.27 -11.67,-43.69 -11.49,-43.23 -11.32,-42.76 -11.15,-42.30 -10.98,-41.83 -10.81,-41.36 -10.65,-40.89 -10.49,-40.41 -10.34,-39.94 -10.19,-39.46 -10.04,-38.99 -9.36,-36.71 -9.07,-35.75 -7.61,-30.86 -7.53,-30.58 -7.45,-30.32 -7.31,-29.85 -7.03,-28.89" via=":136_1_0" dir="s" state="M">
        <param key="origId" value="145_-1"/>
    </connection>
    <connection from="-22" to="30" fromLane="0" toLane="0" shape="9.15,49.07 11.56,67.68 11.69,68.67 11.96,70.65 12.24,72.62 12.38,73.60 12.67,75.58 12.97,77.55 13.27,79.52 13.43,80.50 13.67,81.98 13.83,82.96 14.88,89.25 15.24,91.32 15.59,93.39" via=":159_1_0" dir="s" state="M">
        <param key="origId" value="162_-1"/>
    </connection>
    <connection from="-25" to="-39" fromLane="0" toLane="0" via=":39.25_0_0" dir="s" state="M"/>
    <connection from="-26" to="-25" fromLane="0" toLane="0" via=":26.25_0_0" dir="s" state="M"/>
    <connection from="-29" to="-18" fromLane="0" toLane="0" via=":29.18_0_0" dir="s" state="M"/>
    <connection from="-30" to="-29" fromLane="0" toLane="0" shape="12.14,93.97 11.78,91.90 11.43,89.83 10.76,85.88 10.59,84.90 10.24,82.93 10.07,81.96 9.80,80.48 9.53,79.01 9.34,78.04 9.06,76.57 8.78,75.10 8.49,73.63 8.10,71.68 7.90,70.70 7.60,69.24 7.39,68.26 7.08,66.80 6.87,65.83 3.47,50.06" via=":159_0_0" dir="s" state="M">
        <param key="origId" value="165_-1"/>
    </connection>
    <connection from="-31#0" to="-31#1" fromLane="0" toLane="0" via=":31#1_0_0" dir="s" state="M"/>
    <connection from="-31#1" to="19" fromLane="0" toLane="0" via=":56_1_0" dir="s" state="M"/>
    <connection from="-31#1" to="-26" fromLane="0" toLane="0" via=":56_2_0" dir="l" state="m"/>
    <connection from="-33" to="-11" fromLane="0" toLane="0" via=":33.11_0_0" dir="s" state="M"/>
    <connection from="-35" to="-5" fromLane="0" toLane="0" via=":5.35_0_0" dir="s" state="M"/>
    <connection from="-36" to="-35" fromLane="0" toLane="0" via=":36.35_0_0" dir="s" state="M"/>
    <connection from="-39" to="-16" fromLane="0" toLane="0" via=":39.16_0_0" dir="s" state="M"/>
    <connection from="-41" to="-0" fromLane="0" toLane="0" via=":41.0_0_0" dir="s" state="M"/>
    <connection from="-5" to="-33" fromLane="0" toLane="0" shape="-24.42,9.38 -24.06,9.06 -23.72,8.74 -23.38,8.43 -23.06,8.10 -22.73,7.78 -22.41,7.44 -22.28,7.31 -22.00,7.00 -21.76,6.70 -21.53,6.39 -21.32,6.07 -21.12,5.74 -20.94,5.40 -20.77,5.05 -20.62,4.70 -20.48,4.34 -20.37,3.97 -20.27,3.60 -20.17,3.19 -20.16,3.11 -19.51,-0.35 -19.40,-0.91 -19.27,-1.46 -19.13,-2.02 -18.97,-2.54 -18.93,-2.67" via=":170_3_0" dir="s" state="M">
        <param key="origId" value="409_-1"/>
    </connection>
    <connection from="-9#0" to="-9#1" fromLane="0" toLane="0" via=":9#1_0_0" dir="s" state="M"/>
    <connection from="-9#1" to="23" fromLane="0" toLane="0" shape="-2.14,-20.65 -1.93,-20.21 -1.72,-19.78 -1.51,-19.35 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.45,-16.48 0.74,-16.19 1.05,-15.91 1.36,-15.64 1.68,-15.39 2.01,-15.15 2.35,-14.93 2.70,-14.72 3.06,-14.52 3.42,-14.34 3.81,-14.16 4.02,-14.07 4.77,-13.75 7.41,-12.71 7.84,-12.56 8.26,-12.43 8.69,-12.30 9.12,-12.19 9.56,-12.09 9.99,-11.99 10.43,-11.91 10.86,-11.84 11.30,-11.78 11.74,-11.72 12.18,-11.68 12.60,-11.64 13.01,-11.63 13.37,-11.63 13.72,-11.65 14.08,-11.68 14.43,-11.73 14.78,-11.80 15.13,-11.87 15.51,-11.98 15.67,-12.03" via=":75_1_0" dir="r" state="m">
        <param key="origId" value="133_-1"/>
    </connection>
    <connection from="-9#1" to="-41" fromLane="0" toLane="0" shape="-2.14,-20.65 -1.93,-20.21 -1.72,-19.78 -1.51,-19.35 -1.25,-18.83 -1.04,-18.45 -0.83,-18.10 -0.60,-17.75 -0.35,-17.42 -0.10,-17.09 0.17,-16.78 0.45,-16.48 0.74,-16.19 1.05,-15.91 1.36,-15.64 1.68,-15.39 2.01,-15.15 2.35,-14.93 2.70,-14.72 3.06,-14.52 3.42,-14.34 3.81,-14.16 4.02,-14.07 4.79,-13.75 4.20,-11.13 4.45,-10.55 4.87,-10.33 5.28,-10.10 5.69,-9.85 6.09,-9.59 6.48,-9.32 6.85,-9.04 7.22,-8.74 7.59,-8.44 7.94,-8.12 8.28,-7.79 8.60,-7.45 8.92,-7.10 9.23,-6.74 9.52,-6.37 9.80,-5.99 10.07,-5.60 10.33,-5.20 10.58,-4.79 10.68,-4.60 10.81,-4.38 10.90,-4.20 11.02,-3.96 11.23,-3.53 11.42,-3.09 11.46,-3.00 11.63,-2.55 11.79,-2.10 11.93,-1.65 12.06,-1.19 12.17,-0.73 12.27,-0.27 12.36,0.20 12.42,0.66 12.48,1.14 12.51,1.61 12.54,2.08 12.54,2.55 12.54,3.03 12.51,3.50 12.47,3.97 12.42,4.44 12.35,4.91 12.26,5.38 12.16,5.85 12.12,6.01 12.05,6.30 11.92,6.75 11.77,7.22 11.74,7.32" via=":75_2_0" dir="s" state="m">
        <param key="origId" value="114_-2"/>
    </connection>
    <connection from="1" to="-1" fromLane="0" toLane="0" via=":37.1_0_0" dir="t" state="M"/>
    <connection from="13#0" to="34" fromLane="0" toLane="0" via=":34.13_0_0" dir="l" state="M"/>
    <connection from="13#1" to="13#0" fromLane="0" toLane="0" via=":13#1_0_0" dir="r" state="M"/>
    <connection from="19" to="-19" fromLane="1" toLane="0" via=":24.19_0_0" dir="t" state="M"/>
    <connection from="20" to="-22" fromLane="0" toLane="0" via=":22.20_0_0" dir="s" state="M"/>
    <connection from="21" to="-21" fromLane="0" toLane="1" via=":7.21_0_0" dir="t" state="M"/>
    <connection from="23" to="27" fromLane="0" toLane="0" via=":27.23_0_0" dir="s" state="M"/>
    <connection from="27" to="28" fromLane="0" toLane="0" via=":28.27_0_0" dir="s" state="M"/>
    <connection from="28" to="19" fromLane="0" toLane="1" shape="23.98,-18.85 27.14,-21.08 27.94,-21.65 29.14,-22.54 29.93,-23.13 30.71,-23.73 31.49,-24.33 32.66,-25.25 34.50,-26.72 38.50,-29.96 39.66,-30.90 40.80,-31.85 41.95,-32.80 42.72,-33.43 43.48,-34.06 44.62,-35.02 45.39,-35.65 46.15,-36.28 49.92,-36.32 51.23,-38.04" via=":56_3_0" dir="s" state="M">
        <param key="origId" value="63_2"/>
    </connection>
    <connection from="3" to="-2" fromLane="0" toLane="0" via=":3.2_0_0" dir="s" state="M"/>
    <connection from="30" to="-30" fromLane="0" toLane="0" via=":6.30_0_0" dir="t" state="M"/>
    <connection from="34" to="4" fromLane="0" toLane="0" via=":4.34_0_0" dir="s" state="M"/>
    <connection from="38" to="8" fromLane="0" toLane="0" via=":8.38_0_0" dir="s" state="M"/>
    <connection from="4" to="21" fromLane="0" toLane="0" shape="-13.37,-29.30 -13.68,-31.21 -13.92,-32.70 -14.08,-33.70 -14.39,-35.69 -14.54,-36.69 -14.77,-38.18 -14.91,-39.17 -15.11,-40.50 -15.65,-44.23 -15.79,-45.21 -16.01,-46.68 -14.26,-48.46 -15.43,-52.72 -15.45,-52.82 -15.60,-53.80 -15.76,-54.79" via=":136_0_0" dir="s" state="M">
        <param key="origId" value="140_2"/>
    </connection>
    <connection from="40" to="-36" fromLane="0" toLane="0" via=":40.36_0_0" dir="s" state="M"/>
    <connection from="8" to="3" fromLane="0" toLane="0" via=":8.3_0_0" dir="s" state="M"/>

    <connection from=":13#1_0" to="13#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":136_0" to="21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":136_1" to="-12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":159_0" to="-29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":159_1" to="30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_0" to="38" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":170_1" to="-33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":170_2" to="-33" fromLane="0" toLane="0" via=":170_4_0" dir="t" state="m"/>
    <connection from=":170_4" to="-33" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":170_3" to="-33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22.20_0" to="-22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24.19_0" to="-19" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26.25_0" to="-25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27.23_0" to="27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28.27_0" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29.18_0" to="-18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3.2_0" to="-2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31#1_0" to="-31#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33.11_0" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34.13_0" to="34" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36.35_0" to="-35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37.1_0" to="-1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":39.16_0" to="-16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39.25_0" to="-39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4.34_0" to="4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40.36_0" to="-36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41.0_0" to="-0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_0" to="1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_1" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5.35_0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_0" to="-26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_1" to="19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_2" to="-26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":56_3" to="19" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6.30_0" to="-30" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":7.21_0" to="-21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":75_0" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":75_1" to="23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":75_2" to="-41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":75_3" to="13#1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":75_4" to="23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":75_5" to="-41" fromLane="0" toLane="0" via=":75_6_0" dir="t" state="m"/>
    <connection from=":75_6" to="-41" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":8.3_0" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8.38_0" to="8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9#1_0" to="-9#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9.12_0" to="-9#0" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
