<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-23T18:41:30.240386+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="rdb3.nod.xml"/>
        <edge-files value="rdb3.edg.xml"/>
        <connection-files value="rdb3.con.xml"/>
    </input>

    <output>
        <output-file value="rdb3.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-49.79,-68.85,50.57,28.47" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.394037927318 +lon_0=10.73642971457371 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="1.43" width="3.28" shape="6.94,4.63 6.83,4.60 6.74,4.58 6.66,4.55 6.58,4.52 6.51,4.50 6.45,4.48 6.39,4.45 6.34,4.43 6.28,4.41 6.23,4.39 6.18,4.37 6.12,4.35 6.06,4.34 6.00,4.32 5.92,4.31 5.85,4.29 5.76,4.28 5.67,4.27 5.56,4.26"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.81" length="2.45" width="3.32" shape="-13.66,-26.34 -13.59,-26.51 -13.53,-26.67 -13.47,-26.80 -13.42,-26.93 -13.37,-27.04 -13.33,-27.15 -13.29,-27.25 -13.25,-27.34 -13.21,-27.43 -13.17,-27.52 -13.14,-27.61 -13.10,-27.71 -13.07,-27.81 -13.03,-27.91 -12.99,-28.03 -12.96,-28.16 -12.92,-28.30 -12.87,-28.46 -12.83,-28.64"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.80" width="3.08" shape="-0.31,-63.41 -0.42,-62.92 -0.54,-62.44 -0.65,-61.96 -0.76,-61.47 -0.87,-60.99 -0.99,-60.50 -1.10,-60.02 -1.21,-59.54 -1.32,-59.05 -1.43,-58.57 -1.54,-58.08 -1.65,-57.60 -1.76,-57.12 -1.88,-56.63 -1.99,-56.15 -2.10,-55.66 -2.20,-55.18 -2.31,-54.69 -2.42,-54.21 -2.53,-53.73 -2.64,-53.24 -2.74,-52.76 -2.85,-52.27 -2.96,-51.79 -3.06,-51.30 -3.17,-50.82 -3.27,-50.33 -3.38,-49.85 -3.48,-49.36 -3.59,-48.87 -3.69,-48.39 -3.79,-47.90 -3.89,-47.42 -4.00,-46.93 -4.10,-46.45 -4.20,-45.96 -4.30,-45.47 -4.39,-44.99 -4.49,-44.50 -4.59,-44.01 -4.68,-43.52 -4.77,-43.04 -4.87,-42.55 -4.96,-42.06 -5.05,-41.57 -5.14,-41.08 -5.23,-40.60 -5.31,-40.11 -5.40,-39.62 -5.48,-39.13 -5.57,-38.64 -5.65,-38.15 -5.73,-37.66 -5.81,-37.17 -5.89,-36.68 -5.97,-36.19 -6.04,-35.70 -6.12,-35.21 -6.19,-34.71 -6.26,-34.22"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.26" width="3.50" shape="-11.42,-34.95 -11.30,-35.43 -11.18,-35.91 -11.05,-36.40 -10.93,-36.88 -10.81,-37.36 -10.68,-37.84 -10.56,-38.32 -10.43,-38.80 -10.31,-39.28 -10.18,-39.76 -10.05,-40.24 -9.92,-40.72 -9.79,-41.19 -9.66,-41.67 -9.53,-42.15 -9.40,-42.63 -9.27,-43.11 -9.14,-43.59 -9.01,-44.06 -8.87,-44.54 -8.74,-45.02 -8.60,-45.50 -8.47,-45.97 -8.33,-46.45 -8.20,-46.93 -8.06,-47.40 -7.92,-47.88 -7.79,-48.36 -7.65,-48.83 -7.51,-49.31 -7.38,-49.79 -7.24,-50.27 -7.11,-50.74 -6.98,-51.22 -6.85,-51.70 -6.71,-52.18 -6.58,-52.66 -6.46,-53.13 -6.33,-53.61 -6.20,-54.09 -6.07,-54.57 -5.95,-55.05 -5.82,-55.53 -5.70,-56.01 -5.58,-56.49 -5.45,-56.97 -5.33,-57.45 -5.21,-57.93 -5.09,-58.42 -4.97,-58.90 -4.86,-59.38 -4.74,-59.86 -4.62,-60.34 -4.51,-60.83 -4.39,-61.31 -4.28,-61.79 -4.17,-62.27 -4.05,-62.76 -3.94,-63.24 -3.82,-63.73 -3.71,-64.21"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.68" length="22.31" width="3.33" shape="33.49,11.65 33.02,11.48 32.56,11.31 32.09,11.14 31.62,10.97 31.16,10.80 30.69,10.63 30.22,10.47 29.76,10.30 29.29,10.14 28.82,9.99 28.35,9.84 27.87,9.68 27.40,9.54 26.93,9.39 26.46,9.24 25.98,9.10 25.51,8.96 25.03,8.82 24.56,8.68 24.08,8.54 23.60,8.41 23.13,8.28 22.65,8.15 22.17,8.02 21.69,7.89 21.21,7.77 20.73,7.64 20.25,7.52 19.77,7.40 19.29,7.28 18.81,7.16 18.33,7.04 17.85,6.92 17.37,6.80 16.89,6.68 16.41,6.56 15.92,6.45 15.44,6.33 14.96,6.22 14.48,6.11 13.99,6.00 13.51,5.89 13.02,5.79 12.54,5.69 12.04,5.59"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="23.10" width="3.75" shape="13.05,0.02 13.51,0.20 13.97,0.37 14.44,0.55 14.90,0.72 15.36,0.89 15.82,1.07 16.28,1.24 16.74,1.41 17.20,1.59 17.66,1.76 18.11,1.93 18.57,2.11 19.03,2.28 19.49,2.46 19.95,2.64 20.41,2.81 20.86,2.99 21.32,3.17 21.78,3.34 22.24,3.52 22.69,3.70 23.15,3.87 23.61,4.05 24.07,4.22 24.53,4.39 24.99,4.56 25.46,4.73 25.92,4.89 26.38,5.05 26.84,5.22 27.31,5.38 27.77,5.54 28.24,5.69 28.70,5.85 29.17,6.01 29.63,6.16 30.10,6.32 30.56,6.47 31.03,6.62 31.50,6.78 31.97,6.93 32.43,7.08 32.90,7.23 33.37,7.38 33.84,7.53 34.31,7.69 34.78,7.84"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.28" width="3.50" shape="-32.07,11.81 -31.90,11.59"/>
    </edge>
    <edge id=":j5_0" function="internal">
        <lane id=":j5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.20" shape="-44.38,-11.60 -44.52,-11.63"/>
    </edge>
    <edge id=":j5_1" function="internal">
        <lane id=":j5_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.20" shape="-43.70,-14.73 -43.55,-14.69"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.61" length="2.72" width="3.75" shape="6.83,-1.98 7.02,-1.91 7.20,-1.84 7.35,-1.79 7.50,-1.74 7.63,-1.71 7.75,-1.68 7.87,-1.65 7.98,-1.63 8.08,-1.61 8.19,-1.59 8.30,-1.57 8.41,-1.55 8.53,-1.53 8.65,-1.50 8.79,-1.47 8.93,-1.44 9.09,-1.40 9.27,-1.35 9.47,-1.29"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.48" length="3.41" width="3.50" shape="-25.98,14.69 -26.19,14.84 -26.38,14.97 -26.54,15.09 -26.69,15.20 -26.83,15.31 -26.95,15.41 -27.06,15.51 -27.17,15.60 -27.26,15.70 -27.36,15.79 -27.45,15.89 -27.55,16.00 -27.65,16.11 -27.75,16.23 -27.87,16.36 -27.99,16.50 -28.13,16.65 -28.28,16.83 -28.45,17.01"/>
    </edge>
    <edge id=":j8_0" function="internal">
        <lane id=":j8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="3.50" shape="-29.19,17.82 -29.24,17.88"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="5.64" length="1.80" width="3.29" shape="-7.54,-25.63 -7.56,-25.50 -7.58,-25.38 -7.60,-25.27 -7.61,-25.17 -7.62,-25.08 -7.63,-25.00 -7.64,-24.92 -7.64,-24.85 -7.65,-24.77 -7.65,-24.70 -7.65,-24.63 -7.65,-24.56 -7.64,-24.48 -7.64,-24.39 -7.64,-24.30 -7.63,-24.20 -7.63,-24.09 -7.63,-23.97 -7.62,-23.84"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.06" length="7.66" width="3.75" shape="1.20,4.48 0.65,4.59 0.14,4.67 -0.33,4.72 -0.76,4.76 -1.16,4.79 -1.53,4.80 -1.88,4.81 -2.22,4.82 -2.54,4.84 -2.85,4.87 -3.16,4.91 -3.47,4.98 -3.78,5.06 -4.10,5.18 -4.44,5.33 -4.80,5.53 -5.18,5.76 -5.60,6.05 -6.04,6.39"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="5.72" length="7.27" width="3.75" shape="-2.06,0.41 -2.22,0.87 -2.40,1.32 -2.60,1.76 -2.81,2.20 -3.03,2.63 -3.27,3.05 -3.53,3.46 -3.80,3.86 -4.08,4.26 -4.37,4.64 -4.68,5.01 -5.00,5.37 -5.34,5.72 -5.68,6.06 -6.04,6.39"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.94" length="7.68" width="3.75" shape="-16.68,9.95 -17.24,9.97 -17.74,10.02 -18.18,10.10 -18.58,10.19 -18.93,10.31 -19.25,10.44 -19.54,10.59 -19.81,10.75 -20.07,10.93 -20.32,11.13 -20.57,11.33 -20.83,11.55 -21.10,11.77 -21.39,12.00 -21.72,12.24 -22.08,12.48 -22.48,12.73 -22.93,12.98 -23.44,13.23"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" speed="5.41" length="6.68" width="3.75" shape="-16.68,9.95 -17.15,9.89 -17.63,9.81 -18.10,9.72 -18.56,9.61 -19.02,9.49 -19.48,9.35 -19.93,9.20 -20.38,9.03 -20.82,8.84 -21.25,8.64 -21.67,8.43 -22.09,8.20 -22.50,7.96 -22.90,7.70"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="5.02" length="6.29" width="3.75" shape="-24.29,6.71 -24.66,6.40 -25.02,6.08 -25.36,5.74 -25.70,5.40 -26.02,5.04 -26.33,4.67 -26.63,4.29 -26.92,3.90 -27.19,3.50 -27.44,3.09 -27.69,2.67 -27.92,2.24 -28.13,1.81"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.31" length="6.73" width="3.75" shape="-29.95,7.99 -29.77,7.53 -29.58,7.12 -29.39,6.75 -29.19,6.42 -29.00,6.11 -28.82,5.82 -28.64,5.55 -28.48,5.29 -28.33,5.04 -28.19,4.80 -28.07,4.54 -27.98,4.29 -27.90,4.01 -27.86,3.72 -27.84,3.41 -27.86,3.06 -27.91,2.68 -28.00,2.27 -28.13,1.81"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.82" length="11.65" width="3.20" shape="-28.19,1.61 -28.41,0.88 -28.62,0.19 -28.81,-0.47 -29.00,-1.10 -29.18,-1.69 -29.36,-2.25 -29.55,-2.79 -29.75,-3.29 -29.97,-3.78 -30.21,-4.25 -30.47,-4.70 -30.77,-5.13 -31.10,-5.54 -31.48,-5.95 -31.90,-6.35 -32.37,-6.74 -32.90,-7.13 -33.49,-7.51 -34.14,-7.89"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="5.37" length="11.07" width="3.75" shape="-28.19,1.61 -28.38,1.17 -28.55,0.72 -28.70,0.26 -28.84,-0.20 -28.97,-0.66 -29.07,-1.13 -29.17,-1.60 -29.24,-2.08 -29.30,-2.56 -29.34,-3.04 -29.37,-3.52 -29.38,-4.00 -29.37,-4.48 -29.35,-4.96 -29.31,-5.44 -29.25,-5.92 -29.18,-6.39 -29.09,-6.87 -28.99,-7.34 -28.87,-7.80 -28.73,-8.26 -28.58,-8.72 -28.41,-9.17"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.88" length="11.70" width="3.75" shape="-31.18,-13.54 -30.42,-13.64 -29.72,-13.74 -29.06,-13.85 -28.44,-13.96 -27.85,-14.08 -27.29,-14.21 -26.75,-14.35 -26.24,-14.50 -25.73,-14.66 -25.23,-14.83 -24.73,-15.02 -24.23,-15.22 -23.72,-15.44 -23.19,-15.67 -22.64,-15.92 -22.07,-16.19 -21.46,-16.48 -20.81,-16.79 -20.12,-17.12"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="6.39" length="11.63" width="3.75" shape="-28.32,-9.34 -28.12,-9.79 -27.91,-10.22 -27.69,-10.65 -27.45,-11.08 -27.19,-11.49 -26.93,-11.89 -26.64,-12.29 -26.35,-12.67 -26.04,-13.05 -25.72,-13.41 -25.38,-13.76 -25.04,-14.10 -24.68,-14.43 -24.31,-14.74 -23.93,-15.05 -23.54,-15.33 -23.14,-15.61 -22.73,-15.87 -22.32,-16.11 -21.89,-16.35 -21.46,-16.56 -21.02,-16.76 -20.57,-16.95 -20.12,-17.12"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.90" length="7.50" width="3.63" shape="-19.94,-17.21 -19.46,-17.45 -19.03,-17.69 -18.66,-17.92 -18.33,-18.15 -18.05,-18.38 -17.80,-18.62 -17.59,-18.85 -17.40,-19.10 -17.23,-19.35 -17.08,-19.61 -16.93,-19.89 -16.79,-20.19 -16.64,-20.50 -16.49,-20.83 -16.32,-21.19 -16.12,-21.57 -15.91,-21.98 -15.66,-22.41 -15.37,-22.88"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="5.20" length="7.41" width="3.75" shape="-19.94,-17.21 -19.47,-17.37 -19.00,-17.50 -18.52,-17.63 -18.04,-17.73 -17.55,-17.82 -17.06,-17.89 -16.57,-17.95 -16.08,-17.98 -15.59,-18.00 -15.09,-18.00 -14.60,-17.99 -14.11,-17.95 -13.62,-17.90 -13.13,-17.84 -12.64,-17.75"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.11" length="7.69" width="3.75" shape="-7.25,-20.69 -7.14,-20.13 -7.05,-19.62 -6.99,-19.16 -6.94,-18.72 -6.90,-18.32 -6.88,-17.95 -6.85,-17.60 -6.82,-17.27 -6.79,-16.95 -6.74,-16.64 -6.68,-16.33 -6.60,-16.03 -6.49,-15.72 -6.36,-15.40 -6.18,-15.06 -5.97,-14.71 -5.72,-14.34 -5.41,-13.94 -5.06,-13.50"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="6.26" length="7.45" width="3.75" shape="-11.29,-17.42 -10.82,-17.27 -10.35,-17.10 -9.89,-16.91 -9.44,-16.71 -8.99,-16.49 -8.55,-16.26 -8.12,-16.01 -7.70,-15.74 -7.29,-15.46 -6.89,-15.17 -6.50,-14.86 -6.12,-14.54 -5.76,-14.21 -5.40,-13.86 -5.06,-13.50"/>
    </edge>
    <edge id=":ring7_0" function="internal">
        <lane id=":ring7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.16" length="7.88" width="3.63" shape="-2.45,-9.40 -2.21,-8.88 -1.97,-8.42 -1.74,-8.02 -1.51,-7.67 -1.27,-7.37 -1.03,-7.10 -0.79,-6.87 -0.54,-6.66 -0.29,-6.47 -0.02,-6.30 0.26,-6.12 0.56,-5.95 0.87,-5.77 1.20,-5.57 1.55,-5.35 1.92,-5.10 2.31,-4.82 2.73,-4.50 3.18,-4.13"/>
    </edge>
    <edge id=":ring7_1" function="internal">
        <lane id=":ring7_1_0" index="0" speed="6.13" length="7.74" width="3.75" shape="-2.45,-9.40 -2.27,-8.95 -2.11,-8.49 -1.96,-8.03 -1.83,-7.57 -1.72,-7.10 -1.62,-6.62 -1.54,-6.15 -1.47,-5.67 -1.42,-5.19 -1.39,-4.70 -1.38,-4.22 -1.38,-3.74 -1.40,-3.25 -1.43,-2.77 -1.48,-2.29 -1.55,-1.81"/>
    </edge>

    <edge id="e1" from="ring3" to="j5" priority="1" spreadType="center" shape="-29.26,-5.56 -29.72,-5.73 -30.17,-5.91 -30.62,-6.10 -31.07,-6.29 -31.52,-6.49 -31.96,-6.70 -32.40,-6.92 -32.83,-7.15 -33.26,-7.39 -33.69,-7.63 -34.12,-7.88 -34.55,-8.12 -35.00,-8.34 -35.44,-8.55 -35.90,-8.76 -36.35,-8.96 -36.81,-9.16 -37.27,-9.35 -37.73,-9.54 -38.19,-9.71 -38.66,-9.88 -39.13,-10.05 -39.60,-10.20 -40.07,-10.35 -40.55,-10.50 -41.03,-10.65 -41.50,-10.79 -41.98,-10.93 -42.46,-11.06 -42.94,-11.20 -43.42,-11.33 -43.90,-11.47 -44.38,-11.60">
        <lane id="e1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.91" width="3.20" shape="-34.14,-7.89 -34.55,-8.12 -35.00,-8.34 -35.44,-8.55 -35.90,-8.76 -36.35,-8.96 -36.81,-9.16 -37.27,-9.35 -37.73,-9.54 -38.19,-9.71 -38.66,-9.88 -39.13,-10.05 -39.60,-10.20 -40.07,-10.35 -40.55,-10.50 -41.03,-10.65 -41.50,-10.79 -41.98,-10.93 -42.46,-11.06 -42.94,-11.20 -43.42,-11.33 -43.90,-11.47 -44.38,-11.60"/>
    </edge>
    <edge id="e10" from="j5" to="j1" priority="1">
        <lane id="e10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.88" width="3.20" shape="-44.52,-11.63 -50.20,-13.15"/>
    </edge>
    <edge id="e10r" from="j1" to="j5" priority="1">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.88" width="3.20" shape="-49.38,-16.25 -43.70,-14.73"/>
    </edge>
    <edge id="e11" from="j10" to="j11" priority="1" shape="-11.34,-27.76 -11.28,-27.99 -11.16,-28.47 -11.04,-28.96 -10.93,-29.44 -10.83,-29.93 -10.74,-30.43 -10.67,-30.78 -10.58,-31.27 -10.47,-31.76 -10.37,-32.25 -10.26,-32.73 -10.13,-33.24 -9.74,-34.83">
        <lane id="e11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.47" width="3.32" shape="-12.83,-28.64 -12.77,-28.87 -12.66,-29.34 -12.55,-29.79 -12.46,-30.24 -12.37,-30.74 -12.30,-31.09 -12.21,-31.60 -12.09,-32.11 -11.99,-32.60 -11.87,-33.12 -11.74,-33.64 -11.42,-34.95"/>
    </edge>
    <edge id="e12r" from="j9" to="ring6" priority="1" spreadType="center" shape="-7.62,-24.57 -7.63,-24.09 -7.62,-23.61 -7.60,-23.13 -7.57,-22.66 -7.52,-22.18 -7.46,-21.71 -7.37,-21.25 -7.27,-20.78 -7.16,-20.32 -7.06,-19.86 -6.97,-19.41 -6.90,-18.95 -6.85,-18.50 -6.81,-18.05 -6.79,-17.59 -6.80,-17.14 -6.82,-16.69 -6.87,-16.23 -6.94,-15.78 -7.04,-15.32">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.18" width="3.29" shape="-7.62,-23.84 -7.62,-23.61 -7.60,-23.13 -7.57,-22.66 -7.52,-22.18 -7.46,-21.71 -7.37,-21.25 -7.25,-20.69"/>
    </edge>
    <edge id="e14r" from="j0" to="ring0" priority="1" spreadType="center" shape="5.56,4.26 5.08,4.22 4.60,4.19 4.13,4.17 3.65,4.17 3.18,4.19 2.70,4.23 2.23,4.28 1.77,4.36 1.30,4.46 0.83,4.56 0.37,4.65 -0.10,4.71 -0.56,4.77 -1.02,4.80 -1.48,4.82 -1.94,4.82 -2.40,4.79 -2.86,4.75 -3.32,4.68 -3.78,4.59 -4.24,4.48">
        <lane id="e14r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.39" width="3.28" shape="5.56,4.26 5.08,4.22 4.60,4.19 4.13,4.17 3.65,4.17 3.18,4.19 2.70,4.23 2.23,4.28 1.77,4.36 1.30,4.46 1.20,4.48"/>
    </edge>
    <edge id="e16" from="ring7" to="j6" priority="1" spreadType="center" shape="-1.59,-6.67 -1.13,-6.55 -0.67,-6.41 -0.23,-6.24 0.20,-6.06 0.62,-5.86 1.03,-5.64 1.43,-5.40 1.83,-5.14 2.22,-4.87 2.61,-4.59 2.99,-4.29 3.36,-3.97 3.75,-3.67 4.14,-3.39 4.55,-3.13 4.96,-2.88 5.38,-2.64 5.82,-2.43 6.26,-2.22 6.71,-2.03 7.16,-1.85">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.26" width="3.63" shape="3.18,-4.13 3.36,-3.97 3.75,-3.67 4.14,-3.39 4.55,-3.13 4.96,-2.88 5.38,-2.64 5.82,-2.43 6.26,-2.22 6.71,-2.03 6.83,-1.98"/>
    </edge>
    <edge id="e17r" from="j11" to="j9" priority="1" shape="-7.78,-34.44 -7.92,-33.45 -7.93,-33.35 -8.11,-32.04 -8.25,-31.05 -8.40,-29.87 -8.47,-29.38 -8.54,-28.88 -8.62,-28.39 -8.70,-27.90 -8.80,-27.31 -9.18,-25.18">
        <lane id="e17r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.69" width="3.08" shape="-6.26,-34.22 -6.40,-33.14 -6.58,-31.83 -6.72,-30.85 -6.87,-29.67 -6.95,-29.16 -7.02,-28.65 -7.10,-28.14 -7.18,-27.65 -7.28,-27.04 -7.54,-25.63"/>
    </edge>
    <edge id="e18" from="j12" to="j2" priority="1" shape="34.13,9.76 35.87,10.35 37.29,10.83 38.72,11.31 42.06,12.41 43.01,12.73 44.43,13.21 45.38,13.53 46.80,14.01 48.21,14.51 49.16,14.84 50.57,15.34">
        <lane id="e18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.39" width="3.75" customShape="1" shape="34.78,7.84 36.52,8.43 37.94,8.91 39.36,9.39 42.70,10.49 43.66,10.81 45.08,11.29 46.03,11.61 47.46,12.10 48.88,12.60 49.83,12.93 51.25,13.43"/>
    </edge>
    <edge id="e18r" from="j2" to="j12" priority="1" shape="50.57,15.34 49.16,14.84 48.21,14.51 46.80,14.01 45.38,13.53 44.43,13.21 43.01,12.73 42.06,12.41 38.72,11.31 37.29,10.83 35.87,10.35 34.13,9.76">
        <lane id="e18r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.33" width="3.75" customShape="1" shape="49.90,17.22 48.50,16.72 47.55,16.39 46.15,15.90 44.74,15.42 43.79,15.10 42.37,14.62 41.43,14.30 38.09,13.20 36.65,12.72 35.23,12.24 33.49,11.65"/>
    </edge>
    <edge id="e19" from="ring1" to="j7" priority="1" spreadType="center" shape="-18.47,9.60 -18.76,9.97 -19.07,10.33 -19.39,10.66 -19.72,10.98 -20.07,11.27 -20.43,11.56 -20.80,11.83 -21.19,12.08 -21.59,12.32 -22.00,12.55 -22.41,12.77 -22.85,12.97 -23.29,13.16 -23.72,13.36 -24.14,13.57 -24.56,13.80 -24.97,14.04 -25.38,14.29 -25.78,14.55 -26.17,14.82">
        <lane id="e19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.94" width="3.75" customShape="1" shape="-23.44,13.23 -23.72,13.36 -24.14,13.57 -24.56,13.80 -24.97,14.04 -25.38,14.29 -25.78,14.55 -25.98,14.69"/>
    </edge>
    <edge id="e1r" from="j5" to="ring4" priority="1" spreadType="center" shape="-43.55,-14.69 -43.07,-14.56 -42.58,-14.44 -42.10,-14.32 -41.62,-14.19 -41.13,-14.07 -40.65,-13.96 -40.16,-13.85 -39.68,-13.75 -39.19,-13.65 -38.70,-13.57 -38.21,-13.49 -37.72,-13.42 -37.22,-13.37 -36.73,-13.32 -36.24,-13.28 -35.74,-13.26 -35.24,-13.25 -34.75,-13.25 -34.25,-13.26 -33.75,-13.29 -33.26,-13.32 -32.76,-13.36 -32.26,-13.41 -31.77,-13.46 -31.28,-13.53 -30.78,-13.59 -30.30,-13.63 -29.82,-13.65 -29.34,-13.65 -28.87,-13.62 -28.40,-13.57 -27.94,-13.50 -27.49,-13.40 -27.03,-13.28 -26.58,-13.13 -26.14,-12.95">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.53" width="3.20" shape="-43.55,-14.69 -43.07,-14.56 -42.58,-14.44 -42.10,-14.32 -41.62,-14.19 -41.13,-14.07 -40.65,-13.96 -40.16,-13.85 -39.68,-13.75 -39.19,-13.65 -38.70,-13.57 -38.21,-13.49 -37.72,-13.42 -37.22,-13.37 -36.73,-13.32 -36.24,-13.28 -35.74,-13.26 -35.24,-13.25 -34.75,-13.25 -34.25,-13.26 -33.75,-13.29 -33.26,-13.32 -32.76,-13.36 -32.26,-13.41 -31.77,-13.46 -31.28,-13.53 -31.18,-13.54"/>
    </edge>
    <edge id="e20" from="j6" to="j12" priority="1" shape="8.11,0.32 8.59,0.46 9.07,0.61 9.54,0.76 10.02,0.92 10.49,1.09 10.96,1.26 11.42,1.44 11.89,1.63 12.90,2.04">
        <lane id="e20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.82" width="3.75" customShape="1" shape="9.47,-1.29 9.65,-1.23 10.14,-1.07 10.65,-0.90 11.14,-0.72 11.64,-0.54 12.13,-0.35 12.61,-0.15 13.05,0.02"/>
    </edge>
    <edge id="e21" from="j8" to="j14" priority="1" spreadType="center" shape="-29.24,17.88 -39.84,28.47">
        <lane id="e21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.98" width="3.50" customShape="1" shape="-29.24,17.88 -39.84,28.47"/>
    </edge>
    <edge id="e26" from="j7" to="j8" priority="1">
        <lane id="e26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.09" width="3.50" shape="-28.45,17.01 -29.19,17.82"/>
    </edge>
    <edge id="e28" from="ring5" to="j10" priority="1" spreadType="center" shape="-17.48,-17.88 -17.41,-18.34 -17.31,-18.79 -17.19,-19.24 -17.06,-19.67 -16.90,-20.10 -16.73,-20.52 -16.53,-20.93 -16.32,-21.34 -16.10,-21.75 -15.85,-22.15 -15.60,-22.55 -15.33,-22.94 -15.08,-23.34 -14.84,-23.75 -14.62,-24.16 -14.41,-24.58 -14.20,-25.01 -14.01,-25.45 -13.83,-25.88 -13.66,-26.33 -13.49,-26.78">
        <lane id="e28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.87" width="3.63" shape="-15.37,-22.88 -15.08,-23.34 -14.84,-23.75 -14.62,-24.16 -14.41,-24.58 -14.20,-25.01 -14.01,-25.45 -13.83,-25.88 -13.66,-26.34"/>
    </edge>
    <edge id="e2r" from="j12" to="j0" priority="1" shape="12.34,3.95 11.84,3.86 11.35,3.77 10.86,3.69 9.25,3.43 8.76,3.34 8.27,3.24 7.78,3.13 7.36,3.02">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.20" width="3.33" shape="12.05,5.59 11.54,5.50 11.07,5.41 10.59,5.33 8.98,5.07 8.44,4.97 7.92,4.87 7.39,4.75 6.94,4.63"/>
    </edge>
    <edge id="e4r" from="j4" to="ring2" priority="1" spreadType="center" shape="-31.90,11.59 -31.63,11.18 -31.37,10.77 -31.11,10.35 -30.87,9.92 -30.64,9.49 -30.42,9.06 -30.22,8.62 -30.02,8.17 -29.85,7.72 -29.69,7.26 -29.51,6.81 -29.32,6.37 -29.12,5.94 -28.91,5.51 -28.69,5.10 -28.45,4.70 -28.19,4.30 -27.92,3.92 -27.63,3.55 -27.32,3.19">
        <lane id="e4r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.11" width="3.50" shape="-31.90,11.59 -31.63,11.18 -31.37,10.77 -31.11,10.35 -30.87,9.92 -30.64,9.49 -30.42,9.06 -30.22,8.62 -30.02,8.17 -29.95,7.99"/>
    </edge>
    <edge id="e8" from="j3" to="j11" priority="1" shape="-0.84,-68.85 -1.05,-67.91 -1.39,-66.45 -2.01,-63.81">
        <lane id="e8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.19" width="3.50" shape="0.87,-68.47 0.66,-67.52 0.31,-66.05 -0.31,-63.41"/>
    </edge>
    <edge id="e8r" from="j11" to="j3" priority="1" shape="-2.01,-63.81 -1.39,-66.45 -1.05,-67.91 -0.84,-68.85">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.16" width="3.50" shape="-3.71,-64.21 -3.09,-66.85 -2.76,-68.30 -2.55,-69.23"/>
    </edge>
    <edge id="e9r" from="j13" to="j4" priority="1" spreadType="center" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="17.62" width="3.50" customShape="1" shape="-43.22,25.45 -33.51,13.61 -33.19,13.24 -32.90,12.87 -32.60,12.49 -32.29,12.09 -32.07,11.81"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="-4.24,4.48 -5.77,6.17 -7.56,7.59 -9.55,8.70 -11.69,9.47 -13.93,9.88 -16.21,9.93 -18.47,9.60">
        <lane id="ring0_1_0" index="0" speed="8.33" length="11.52" width="3.75" customShape="1" shape="-6.04,6.39 -7.56,7.59 -9.55,8.70 -11.69,9.47 -13.93,9.88 -16.68,9.95"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="-18.47,9.60 -20.61,8.93 -22.61,7.92 -24.43,6.60 -26.01,5.02 -27.32,3.19">
        <lane id="ring1_2_0" index="0" speed="8.33" length="1.70" width="3.75" customShape="1" shape="-22.90,7.70 -24.29,6.71"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-27.32,3.19 -28.34,1.15 -29.01,-1.03 -29.32,-3.28 -29.26,-5.56">
        <lane id="ring2_3_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="-28.13,1.81 -28.19,1.61"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-29.26,-5.56 -28.89,-7.56 -28.24,-9.49 -27.32,-11.30 -26.14,-12.95">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="-28.41,-9.17 -28.32,-9.34"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-26.14,-12.95 -24.74,-14.43 -23.13,-15.68 -21.36,-16.69 -19.47,-17.43 -17.48,-17.88">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.20" width="3.75" customShape="1" shape="-20.12,-17.12 -19.94,-17.21"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="-17.48,-17.88 -15.28,-18.05 -13.09,-17.86 -10.94,-17.34 -8.91,-16.48 -7.04,-15.32">
        <lane id="ring5_6_0" index="0" speed="8.33" length="1.39" width="3.75" customShape="1" shape="-12.64,-17.75 -11.29,-17.42"/>
    </edge>
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" spreadType="center" shape="-7.04,-15.32 -5.45,-13.96 -4.09,-12.37 -2.97,-10.61 -2.14,-8.69 -1.59,-6.67">
        <lane id="ring6_7_0" index="0" speed="8.33" length="4.89" width="3.75" customShape="1" shape="-5.06,-13.50 -4.09,-12.37 -2.97,-10.61 -2.45,-9.40"/>
    </edge>
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" spreadType="center" shape="-1.59,-6.67 -1.35,-4.33 -1.50,-1.97 -2.04,0.32 -2.97,2.50 -4.24,4.48">
        <lane id="ring7_0_0" index="0" speed="8.33" length="2.28" width="3.75" customShape="1" shape="-1.55,-1.81 -2.06,0.41"/>
    </edge>

    <junction id="j0" type="priority" x="7.36" y="3.02" incLanes="e2r_0" intLanes=":j0_0_0" shape="6.57,6.25 7.41,3.03 6.76,2.84 6.53,2.77 6.30,2.71 6.02,2.66 5.64,2.62 5.37,5.89 5.82,5.97 5.97,6.03 6.12,6.10 6.31,6.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="-49.79" y="-14.70" incLanes="e10_0" intLanes="" shape="-49.79,-14.70 -50.62,-11.61 -49.79,-14.70"/>
    <junction id="j10" type="priority" x="-11.34" y="-27.76" incLanes="e28_0" intLanes=":j10_0_0" shape="-11.22,-28.22 -14.43,-29.06 -14.71,-28.26 -14.85,-28.00 -15.00,-27.74 -15.17,-27.42 -15.35,-26.98 -11.96,-25.70 -11.63,-26.61 -11.54,-26.94 -11.45,-27.27 -11.36,-27.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j11" type="priority" x="-5.87" y="-49.12" incLanes="e8_0 e11_0" intLanes=":j11_0_0 :j11_1_0" shape="1.40,-63.01 -5.42,-64.61 -13.07,-35.19 -4.73,-34.01 -3.79,-40.25 -2.97,-44.84 -2.16,-48.60 -1.24,-52.34 -0.09,-56.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j12" type="priority" x="23.23" y="5.90" incLanes="e18r_0 e20_0" intLanes=":j12_0_0 :j12_1_0" shape="32.89,13.43 35.38,6.06 13.39,-1.86 11.75,7.23 16.35,8.12 19.73,8.92 22.47,9.73 25.18,10.68 28.45,11.87">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j13" type="dead_end" x="-43.22" y="25.45" incLanes="" intLanes="" shape="-41.87,26.56 -44.57,24.34"/>
    <junction id="j14" type="dead_end" x="-39.84" y="28.47" incLanes="e21_0" intLanes="" shape="-38.60,29.71 -41.08,27.23"/>
    <junction id="j2" type="dead_end" x="50.57" y="15.34" incLanes="e18_0" intLanes="" shape="50.53,15.45 49.27,18.99 51.87,11.66"/>
    <junction id="j3" type="dead_end" x="-0.84" y="-68.85" incLanes="e8r_0" intLanes="" shape="-0.84,-68.85 -4.26,-69.61 -0.84,-68.85"/>
    <junction id="j4" type="priority" x="-30.60" y="12.77" incLanes="e9r_0" intLanes=":j4_0_0" shape="-30.41,12.51 -33.34,10.59 -33.45,10.73 -30.69,12.89">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="priority" x="-44.11" y="-13.18" incLanes="e1_0 e10r_0" intLanes=":j5_0_0 :j5_1_0" shape="-44.73,-10.04 -43.06,-16.21 -43.36,-16.29 -45.01,-10.11">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j6" type="priority" x="8.09" y="0.31" incLanes="e16_0" intLanes=":j6_0_0" shape="8.90,0.50 10.03,-3.08 7.51,-3.67 6.16,-0.29 7.16,0.05 7.52,0.14 7.88,0.22 8.32,0.33">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-28.70" y="14.69" incLanes="e19_0" intLanes=":j7_0_0" shape="-24.92,16.23 -27.05,13.15 -28.16,14.01 -28.50,14.37 -28.82,14.75 -29.21,15.22 -29.74,15.83 -27.16,18.19 -26.40,17.38 -26.12,17.12 -25.82,16.87 -25.44,16.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="priority" x="-30.48" y="16.64" incLanes="e26_0" intLanes=":j8_0_0" shape="-27.86,18.96 -30.44,16.60 -30.52,16.68 -28.04,19.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j9" type="priority" x="-9.18" y="-25.18" incLanes="e17r_0" intLanes=":j9_0_0" shape="-6.02,-25.36 -9.05,-25.90 -9.19,-25.15 -9.24,-24.89 -9.26,-24.63 -9.27,-24.31 -9.27,-23.87 -5.98,-23.80 -6.03,-24.38 -6.06,-24.59 -6.07,-24.79 -6.06,-25.03">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="-4.24" y="4.48" incLanes="e14r_0 ring7_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="0.83,6.23 1.57,2.73 0.34,2.70 -0.04,2.46 -0.26,2.07 -0.33,1.52 -0.23,0.83 -3.88,-0.01 -4.52,2.14 -4.92,2.85 -5.46,3.46 -6.20,4.11 -7.21,4.92 -4.88,7.85 -3.01,6.74 -2.24,6.56 -1.43,6.49 -0.44,6.42">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="-18.47" y="9.60" incLanes="ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0" shape="-16.64,11.82 -16.73,8.07 -18.76,7.96 -19.46,7.73 -20.11,7.37 -20.86,6.86 -21.81,6.17 -23.98,9.23 -23.18,10.07 -23.11,10.46 -23.25,10.83 -23.62,11.19 -24.21,11.52 -22.66,14.94 -20.49,13.51 -19.77,12.87 -19.02,12.35 -18.05,11.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-27.32" y="3.19" incLanes="ring1_2_0 e4r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-25.37,8.24 -23.20,5.18 -25.13,3.60 -25.66,2.88 -26.06,2.06 -26.41,1.02 -26.84,-0.35 -30.42,0.76 -30.04,2.98 -30.18,3.79 -30.48,4.59 -30.90,5.54 -31.38,6.79 -28.55,9.16 -27.72,7.99 -27.22,7.72 -26.66,7.68 -26.04,7.85">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-29.26" y="-5.56" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-26.43,-8.93 -29.78,-10.61 -33.58,-9.41 -34.71,-6.37 -29.57,3.48 -25.81,2.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-26.14" y="-12.95" incLanes="e1r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="-18.33,-16.26 -20.56,-19.07 -30.57,-15.21 -31.80,-11.85 -30.30,-9.58 -26.94,-7.90">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="-17.48" y="-17.88" incLanes="ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="-13.08,-15.93 -12.20,-19.57 -13.50,-20.18 -13.82,-20.63 -13.91,-21.17 -13.79,-21.81 -13.44,-22.55 -17.32,-23.22 -18.49,-21.13 -18.94,-20.39 -19.50,-19.77 -20.30,-19.21 -21.49,-18.66 -20.09,-15.18 -17.58,-16.14 -16.65,-16.35 -15.70,-16.39 -14.57,-16.25">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="-7.04" y="-15.32" incLanes="e12r_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="-6.48,-12.29 -3.63,-14.72 -4.83,-16.54 -5.04,-17.29 -5.15,-18.10 -5.26,-19.08 -5.48,-20.35 -9.00,-21.03 -9.01,-19.79 -9.24,-19.41 -9.62,-19.20 -10.16,-19.14 -10.85,-19.25 -11.73,-15.60 -9.48,-14.94 -8.73,-14.56 -8.07,-14.03 -7.36,-13.30">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring7" type="priority" x="-1.59" y="-6.67" incLanes="ring6_7_0" intLanes=":ring7_0_0 :ring7_1_0" shape="-3.37,-2.23 0.28,-1.39 0.77,-2.45 1.13,-2.68 1.56,-2.72 2.08,-2.57 2.64,-2.24 3.72,-6.03 1.77,-7.32 1.05,-7.76 0.43,-8.27 -0.15,-9.01 -0.73,-10.15 -4.17,-8.65 -3.23,-6.37 -3.01,-5.51 -2.97,-4.64 -3.09,-3.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="e1" to="e10" fromLane="0" toLane="0" via=":j5_0_0" dir="s" state="M"/>
    <connection from="e10r" to="e1r" fromLane="0" toLane="0" via=":j5_1_0" dir="s" state="M"/>
    <connection from="e11" to="e8r" fromLane="0" toLane="0" shape="-11.42,-34.95 -11.30,-35.43 -11.18,-35.91 -11.05,-36.40 -10.93,-36.88 -10.81,-37.36 -10.68,-37.84 -10.56,-38.32 -10.43,-38.80 -10.31,-39.28 -10.18,-39.76 -10.05,-40.24 -9.92,-40.72 -9.79,-41.19 -9.66,-41.67 -9.53,-42.15 -9.40,-42.63 -9.27,-43.11 -9.14,-43.59 -9.01,-44.06 -8.87,-44.54 -8.74,-45.02 -8.60,-45.50 -8.47,-45.97 -8.33,-46.45 -8.20,-46.93 -8.06,-47.40 -7.92,-47.88 -7.79,-48.36 -7.65,-48.83 -7.51,-49.31 -7.38,-49.79 -7.24,-50.27 -7.11,-50.74 -6.98,-51.22 -6.85,-51.70 -6.71,-52.18 -6.58,-52.66 -6.46,-53.13 -6.33,-53.61 -6.20,-54.09 -6.07,-54.57 -5.95,-55.05 -5.82,-55.53 -5.70,-56.01 -5.58,-56.49 -5.45,-56.97 -5.33,-57.45 -5.21,-57.93 -5.09,-58.42 -4.97,-58.90 -4.86,-59.38 -4.74,-59.86 -4.62,-60.34 -4.51,-60.83 -4.39,-61.31 -4.28,-61.79 -4.17,-62.27 -4.05,-62.76 -3.94,-63.24 -3.82,-63.73 -3.71,-64.21" via=":j11_1_0" dir="s" state="M"/>
    <connection from="e12r" to="ring6_7" fromLane="0" toLane="0" speed="4.11" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e14r" to="ring0_1" fromLane="0" toLane="0" speed="4.06" via=":ring0_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e16" to="e20" fromLane="0" toLane="0" speed="5.61" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e17r" to="e12r" fromLane="0" toLane="0" speed="5.64" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e18r" to="e2r" fromLane="0" toLane="0" speed="13.68" shape="33.49,11.65 33.02,11.48 32.56,11.31 32.09,11.14 31.62,10.97 31.16,10.80 30.69,10.63 30.22,10.47 29.76,10.30 29.29,10.14 28.82,9.99 28.35,9.84 27.87,9.68 27.40,9.54 26.93,9.39 26.46,9.24 25.98,9.10 25.51,8.96 25.03,8.82 24.56,8.68 24.08,8.54 23.60,8.41 23.13,8.28 22.65,8.15 22.17,8.02 21.69,7.89 21.21,7.77 20.73,7.64 20.25,7.52 19.77,7.40 19.29,7.28 18.81,7.16 18.33,7.04 17.85,6.92 17.37,6.80 16.89,6.68 16.41,6.56 15.92,6.45 15.44,6.33 14.96,6.22 14.48,6.11 13.99,6.00 13.51,5.89 13.02,5.79 12.54,5.69 12.05,5.59" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e19" to="e26" fromLane="0" toLane="0" speed="5.48" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e1r" to="ring4_5" fromLane="0" toLane="0" speed="7.88" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e20" to="e18" fromLane="0" toLane="0" shape="13.05,0.02 13.51,0.20 13.97,0.37 14.44,0.55 14.90,0.72 15.36,0.89 15.82,1.07 16.28,1.24 16.74,1.41 17.20,1.59 17.66,1.76 18.11,1.93 18.57,2.11 19.03,2.28 19.49,2.46 19.95,2.64 20.41,2.81 20.86,2.99 21.32,3.17 21.78,3.34 22.24,3.52 22.69,3.70 23.15,3.87 23.61,4.05 24.07,4.22 24.53,4.39 24.99,4.56 25.46,4.73 25.92,4.89 26.38,5.05 26.84,5.22 27.31,5.38 27.77,5.54 28.24,5.69 28.70,5.85 29.17,6.01 29.63,6.16 30.10,6.32 30.56,6.47 31.03,6.62 31.50,6.78 31.97,6.93 32.43,7.08 32.90,7.23 33.37,7.38 33.84,7.53 34.31,7.69 34.78,7.84" via=":j12_1_0" dir="s" state="M"/>
    <connection from="e26" to="e21" fromLane="0" toLane="0" via=":j8_0_0" dir="s" state="M"/>
    <connection from="e28" to="e11" fromLane="0" toLane="0" speed="6.81" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e2r" to="e14r" fromLane="0" toLane="0" speed="5.48" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e4r" to="ring2_3" fromLane="0" toLane="0" speed="3.31" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e8" to="e17r" fromLane="0" toLane="0" shape="-0.31,-63.41 -0.42,-62.92 -0.54,-62.44 -0.65,-61.96 -0.76,-61.47 -0.87,-60.99 -0.99,-60.50 -1.10,-60.02 -1.21,-59.54 -1.32,-59.05 -1.43,-58.57 -1.54,-58.08 -1.65,-57.60 -1.76,-57.12 -1.88,-56.63 -1.99,-56.15 -2.10,-55.66 -2.20,-55.18 -2.31,-54.69 -2.42,-54.21 -2.53,-53.73 -2.64,-53.24 -2.74,-52.76 -2.85,-52.27 -2.96,-51.79 -3.06,-51.30 -3.17,-50.82 -3.27,-50.33 -3.38,-49.85 -3.48,-49.36 -3.59,-48.87 -3.69,-48.39 -3.79,-47.90 -3.89,-47.42 -4.00,-46.93 -4.10,-46.45 -4.20,-45.96 -4.30,-45.47 -4.39,-44.99 -4.49,-44.50 -4.59,-44.01 -4.68,-43.52 -4.77,-43.04 -4.87,-42.55 -4.96,-42.06 -5.05,-41.57 -5.14,-41.08 -5.23,-40.60 -5.31,-40.11 -5.40,-39.62 -5.48,-39.13 -5.57,-38.64 -5.65,-38.15 -5.73,-37.66 -5.81,-37.17 -5.89,-36.68 -5.97,-36.19 -6.04,-35.70 -6.12,-35.21 -6.19,-34.71 -6.26,-34.22" via=":j11_0_0" dir="s" state="M"/>
    <connection from="e9r" to="e4r" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="ring0_1" to="e19" fromLane="0" toLane="0" speed="3.94" via=":ring1_0_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="5.41" shape="-16.68,9.95 -17.15,9.89 -17.63,9.81 -18.10,9.72 -18.56,9.61 -19.02,9.49 -19.48,9.35 -19.93,9.20 -20.38,9.03 -20.82,8.84 -21.25,8.64 -21.67,8.43 -22.09,8.20 -22.50,7.96 -22.90,7.70" via=":ring1_1_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="5.02" shape="-24.29,6.71 -24.66,6.40 -25.02,6.08 -25.36,5.74 -25.70,5.40 -26.02,5.04 -26.33,4.67 -26.63,4.29 -26.92,3.90 -27.19,3.50 -27.44,3.09 -27.69,2.67 -27.92,2.24 -28.13,1.81" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e1" fromLane="0" toLane="0" speed="4.82" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="5.37" shape="-28.19,1.61 -28.38,1.17 -28.55,0.72 -28.70,0.26 -28.84,-0.20 -28.97,-0.66 -29.07,-1.13 -29.17,-1.60 -29.24,-2.08 -29.30,-2.56 -29.34,-3.04 -29.37,-3.52 -29.38,-4.00 -29.37,-4.48 -29.35,-4.96 -29.31,-5.44 -29.25,-5.92 -29.18,-6.39 -29.09,-6.87 -28.99,-7.34 -28.87,-7.80 -28.73,-8.26 -28.58,-8.72 -28.41,-9.17" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="6.39" shape="-28.32,-9.34 -28.12,-9.79 -27.91,-10.22 -27.69,-10.65 -27.45,-11.08 -27.19,-11.49 -26.93,-11.89 -26.64,-12.29 -26.35,-12.67 -26.04,-13.05 -25.72,-13.41 -25.38,-13.76 -25.04,-14.10 -24.68,-14.43 -24.31,-14.74 -23.93,-15.05 -23.54,-15.33 -23.14,-15.61 -22.73,-15.87 -22.32,-16.11 -21.89,-16.35 -21.46,-16.56 -21.02,-16.76 -20.57,-16.95 -20.12,-17.12" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="e28" fromLane="0" toLane="0" speed="3.90" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" speed="5.20" shape="-19.94,-17.21 -19.47,-17.37 -19.00,-17.50 -18.52,-17.63 -18.04,-17.73 -17.55,-17.82 -17.06,-17.89 -16.57,-17.95 -16.08,-17.98 -15.59,-18.00 -15.09,-18.00 -14.60,-17.99 -14.11,-17.95 -13.62,-17.90 -13.13,-17.84 -12.64,-17.75" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" speed="6.26" shape="-11.29,-17.42 -10.82,-17.27 -10.35,-17.10 -9.89,-16.91 -9.44,-16.71 -8.99,-16.49 -8.55,-16.26 -8.12,-16.01 -7.70,-15.74 -7.29,-15.46 -6.89,-15.17 -6.50,-14.86 -6.12,-14.54 -5.76,-14.21 -5.40,-13.86 -5.06,-13.50" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_7" to="e16" fromLane="0" toLane="0" speed="4.16" via=":ring7_0_0" dir="r" state="M"/>
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" speed="6.13" shape="-2.45,-9.40 -2.27,-8.95 -2.11,-8.49 -1.96,-8.03 -1.83,-7.57 -1.72,-7.10 -1.62,-6.62 -1.54,-6.15 -1.47,-5.67 -1.42,-5.19 -1.39,-4.70 -1.38,-4.22 -1.38,-3.74 -1.40,-3.25 -1.43,-2.77 -1.48,-2.29 -1.55,-1.81" via=":ring7_1_0" dir="s" state="M"/>
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" speed="5.72" shape="-2.06,0.41 -2.22,0.87 -2.40,1.32 -2.60,1.76 -2.81,2.20 -3.03,2.63 -3.27,3.05 -3.53,3.46 -3.80,3.86 -4.08,4.26 -4.37,4.64 -4.68,5.01 -5.00,5.37 -5.34,5.72 -5.68,6.06 -6.04,6.39" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e14r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_0" to="e17r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_1" to="e8r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_0" to="e2r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_1" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e4r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j5_1" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j8_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring0_0" to="ring0_1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="e19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_1" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="e28" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring7_0" to="e16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring7_1" to="ring7_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0"/>

</net>
