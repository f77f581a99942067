<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T04:56:25.641515+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/wt-networks/networks/src/rdb2/rdb2.nod.xml"/>
        <edge-files value="/work/wt-networks/networks/src/rdb2/rdb2.edg.xml"/>
        <connection-files value="/work/wt-networks/networks/src/rdb2/rdb2.con.xml"/>
    </input>

    <output>
        <output-file value="/work/wt-networks/networks/.rdb2.net.xml.i89fcfcl.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-298.64,-331.26,163.10,307.80" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.38910106975534 +lon_0=10.73518457232725 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs "/>

    <edge id=":j0_0" function="internal">
        <lane id=":j0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="3.50" shape="-159.53,290.93 -159.69,291.20"/>
    </edge>
    <edge id=":j0_1" function="internal">
        <lane id=":j0_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.28" width="3.50" shape="-162.70,289.41 -162.56,289.17"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-296.21,-325.90,0.08 -296.31,-326.01,0.08"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-291.08,-330.66,0.08 -290.98,-330.55,0.08"/>
        <lane id=":j10_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="3.50" shape="-293.69,-328.34,0.08 -293.59,-328.22,0.08"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.10" width="4.00" shape="22.84,-35.11,0.04 22.84,-35.10,0.04"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.01" width="4.00" shape="57.91,57.95,0.08 56.18,55.49,0.08"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.47" shape="59.81,52.85,0.08 60.31,53.59,0.08 60.60,54.13,0.08 60.89,54.67,0.08 61.38,55.41,0.08"/>
    </edge>
    <edge id=":j14_0" function="internal">
        <lane id=":j14_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.29" width="4.12" shape="155.33,193.86,0.08 155.19,193.60,0.08"/>
    </edge>
    <edge id=":j14_1" function="internal">
        <lane id=":j14_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.31" width="4.47" shape="158.89,191.43,0.08 159.05,191.69,0.08"/>
    </edge>
    <edge id=":j15_0" function="internal">
        <lane id=":j15_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.11" width="5.74" shape="24.82,21.57,0.08 24.04,21.11,0.06 23.42,20.94,0.04 22.79,20.77,0.02 22.01,20.31"/>
    </edge>
    <edge id=":j16_0" function="internal">
        <lane id=":j16_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.15" width="4.00" shape="18.35,-24.63,0.04 18.29,-24.49"/>
    </edge>
    <edge id=":j17_0" function="internal">
        <lane id=":j17_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.96" shape="5.39,-29.77,0.08 8.18,-30.89,0.08"/>
    </edge>
    <edge id=":j18_0" function="internal">
        <lane id=":j18_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.02" width="4.19" shape="-20.86,-14.22 -21.47,-14.87,0.02 -21.84,-15.36,0.04 -22.21,-15.86,0.06 -22.83,-16.50,0.08"/>
    </edge>
    <edge id=":j19_0" function="internal">
        <lane id=":j19_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.11" width="4.30" shape="12.43,-27.00 12.48,-27.09,0.04"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.30" width="4.50" shape="39.57,27.54,0.08 39.77,27.77,0.08"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="2.99" width="5.31" shape="-6.31,-26.18,0.08 -3.36,-26.61,0.08"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.34" width="3.50" shape="-46.66,-44.31 -47.93,-45.99 -47.98,-46.06 -48.28,-46.45 -48.58,-46.84 -48.88,-47.23 -48.95,-47.89"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.30" width="3.50" shape="-43.42,-52.18 -43.08,-51.74 -42.76,-51.33 -42.44,-50.91 -42.13,-50.50 -42.06,-50.41 -40.80,-48.74"/>
        <lane id=":j21_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.30" width="3.50" shape="-46.19,-50.03 -45.84,-49.60 -45.53,-49.19 -45.22,-48.79 -44.92,-48.39 -44.85,-48.30 -43.59,-46.63"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.19" width="4.30" shape="46.84,43.55 45.52,41.92 44.83,41.08 44.08,40.42"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.28" width="4.98" shape="47.47,37.59 48.33,38.24 48.63,38.62 49.01,39.08 50.34,40.73"/>
    </edge>
    <edge id=":j23_0" function="internal">
        <lane id=":j23_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="164.43" width="4.00" shape="110.98,-212.92 110.34,-213.14 39.32,-70.28 38.38,-68.40 37.44,-66.51"/>
    </edge>
    <edge id=":j23_1" function="internal">
        <lane id=":j23_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="163.66" width="3.80" shape="33.88,-68.31 34.89,-70.14 35.83,-72.02 52.17,-104.87 52.83,-106.20 53.49,-107.55 53.92,-108.44 54.36,-109.34 87.51,-178.09 88.15,-179.44 89.01,-181.24 89.65,-182.59 105.09,-215.66"/>
    </edge>
    <edge id=":j24_0" function="internal">
        <lane id=":j24_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.60" width="5.43" shape="-31.61,-37.00 -30.95,-36.21 -30.58,-35.77 -30.26,-35.39 -29.44,-34.44 -29.12,-34.08 -28.80,-33.74 -28.47,-33.40 -28.13,-33.06 -27.78,-32.74 -27.43,-32.42 -27.08,-32.10 -26.72,-31.80 -26.35,-31.50 -25.98,-31.20 -25.61,-30.92 -25.23,-30.64 -24.84,-30.36 -24.45,-30.09 -24.06,-29.83 -23.67,-29.58 -23.27,-29.33 -22.86,-29.09 -22.46,-28.85 -22.05,-28.62 -21.86,-28.51 -21.65,-28.40 -21.23,-28.17 -20.82,-27.96 -20.40,-27.75 -19.98,-27.54 -19.73,-27.42 -19.32,-27.24 -18.92,-27.06 -18.52,-26.90 -18.11,-26.75 -17.70,-26.60 -17.29,-26.46 -16.88,-26.34 -16.46,-26.22 -16.05,-26.11 -15.63,-26.01 -15.21,-25.92 -14.81,-25.88"/>
    </edge>
    <edge id=":j24_1" function="internal">
        <lane id=":j24_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="22.61" width="4.17" shape="-34.28,-34.74 -33.64,-33.97 -32.93,-33.13 -32.61,-32.76 -32.29,-32.39 -31.97,-32.03 -31.64,-31.67 -31.31,-31.31 -30.98,-30.96 -30.64,-30.61 -30.30,-30.27 -29.95,-29.93 -29.61,-29.59 -29.23,-29.22 -28.87,-28.89 -28.52,-28.55 -28.16,-28.22 -27.80,-27.89 -27.44,-27.57 -27.08,-27.24 -26.71,-26.92 -26.35,-26.60 -25.98,-26.28 -25.71,-26.06 -24.12,-24.69 -21.17,-22.23 -20.63,-21.79 -19.85,-21.16 -17.70,-19.45"/>
    </edge>
    <edge id=":j25_0" function="internal">
        <lane id=":j25_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.80" width="3.50" shape="-11.92,36.46 -14.90,42.05 -15.85,43.82 -16.57,45.14 -17.53,46.90 -18.26,48.22 -19.24,49.98 -25.17,60.58 -25.47,61.10 -25.95,61.97 -26.19,62.41 -26.48,62.94 -26.97,63.82 -27.44,64.14"/>
    </edge>
    <edge id=":j25_1" function="internal">
        <lane id=":j25_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="31.28" width="4.00" shape="-30.48,62.40 -30.46,61.86 -29.98,61.00 -29.69,60.48 -28.68,58.64 -26.59,54.83 -26.35,54.40 -26.13,53.97 -25.90,53.54 -25.68,53.11 -25.46,52.68 -25.24,52.24 -25.02,51.81 -24.81,51.37 -24.61,50.93 -24.40,50.49 -24.20,50.05 -24.00,49.61 -23.81,49.16 -23.61,48.72 -23.42,48.27 -23.24,47.82 -23.06,47.37 -22.88,46.92 -22.47,45.89 -22.28,45.41 -22.09,44.94 -21.90,44.47 -21.71,44.00 -21.51,43.53 -21.32,43.06 -21.12,42.59 -20.91,42.13 -20.71,41.66 -20.51,41.19 -20.30,40.73 -20.09,40.27 -19.88,39.80 -19.66,39.34 -19.45,38.88 -18.86,37.63 -18.44,36.73 -18.03,35.83 -17.62,34.93 -17.26,34.13"/>
    </edge>
    <edge id=":j26_0" function="internal">
        <lane id=":j26_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.20" width="4.00" shape="8.67,-31.12 9.11,-31.35 9.52,-31.56 9.92,-31.79 10.32,-32.01 10.71,-32.25 11.11,-32.49 11.49,-32.74 11.88,-32.99 12.26,-33.25 12.64,-33.51 13.01,-33.78 13.38,-34.06 13.75,-34.34 14.11,-34.63 14.46,-34.92 14.82,-35.22 15.16,-35.53 15.51,-35.84 15.85,-36.15 16.18,-36.48 16.35,-36.64 16.69,-36.98 17.02,-37.32 17.34,-37.66 17.66,-38.01 17.97,-38.36 18.28,-38.71 18.58,-39.07 18.88,-39.43 19.17,-39.80 19.46,-40.17 19.74,-40.55 20.02,-40.93 20.29,-41.31 20.55,-41.70 20.81,-42.09 21.07,-42.49 21.32,-42.89 21.56,-43.29 21.80,-43.70 22.03,-44.11 22.25,-44.52 22.48,-44.94 22.60,-45.19 24.39,-49.78 25.66,-51.50"/>
    </edge>
    <edge id=":j26_1" function="internal">
        <lane id=":j26_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="27.36" width="4.00" shape="12.67,-27.44 12.97,-27.98 16.93,-35.10 17.67,-36.42 18.59,-38.04 19.09,-38.91 19.52,-39.65 20.02,-40.52 20.90,-42.03 21.14,-42.45 21.38,-42.87 21.61,-43.29 21.84,-43.71 22.06,-44.14 22.29,-44.57 22.50,-45.00 22.71,-45.42 24.75,-49.61 25.66,-51.50"/>
    </edge>
    <edge id=":j3_0" function="internal">
        <lane id=":j3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.91" width="4.00" shape="-7.20,27.69 -7.65,28.48"/>
    </edge>
    <edge id=":j4_0" function="internal">
        <lane id=":j4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="12.62" length="2.64" width="4.60" shape="-15.41,-17.52,0.08 -14.79,-17.03,0.06 -14.35,-16.71,0.04 -13.87,-16.47,0.02 -13.14,-16.21"/>
    </edge>
    <edge id=":j6_0" function="internal">
        <lane id=":j6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.01" width="4.50" shape="26.81,14.52 28.95,16.63,0.08"/>
    </edge>
    <edge id=":j7_0" function="internal">
        <lane id=":j7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.14" width="4.00" shape="-13.90,26.24 -13.85,26.11"/>
    </edge>
    <edge id=":j9_0" function="internal">
        <lane id=":j9_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.32" width="3.50" shape="-70.61,-71.45,0.08 -70.82,-71.70,0.08"/>
    </edge>
    <edge id=":j9_1" function="internal">
        <lane id=":j9_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.29" width="3.50" shape="-65.38,-76.10,0.08 -65.20,-75.89,0.08"/>
        <lane id=":j9_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.29" width="3.50" shape="-68.10,-73.90,0.08 -67.91,-73.67,0.08"/>
    </edge>
    <edge id=":ring0_0" function="internal">
        <lane id=":ring0_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.53" width="4.90" shape="19.33,0.52 19.50,3.57 19.99,5.70 20.97,7.69 22.59,10.30"/>
    </edge>
    <edge id=":ring0_1" function="internal">
        <lane id=":ring0_1_0" index="0" speed="8.33" length="11.94" width="4.00" shape="19.33,0.52 19.24,3.81 18.73,6.47 17.61,8.90 15.67,11.53"/>
    </edge>
    <edge id=":ring1_0" function="internal">
        <lane id=":ring1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.72" width="4.00" shape="12.67,19.17 8.97,18.95 5.33,18.62 1.71,18.11 -1.93,17.40"/>
    </edge>
    <edge id=":ring1_1" function="internal">
        <lane id=":ring1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="19.79" width="4.00" shape="15.60,11.61 12.33,14.64 7.96,17.82 3.49,20.88 -0.12,23.58"/>
    </edge>
    <edge id=":ring1_2" function="internal">
        <lane id=":ring1_2_0" index="0" speed="8.33" length="19.49" width="4.00" shape="15.60,11.61 11.93,15.05 7.78,17.16 3.16,17.95 -1.93,17.40"/>
    </edge>
    <edge id=":ring2_0" function="internal">
        <lane id=":ring2_0_0" index="0" speed="8.33" length="10.90" width="4.00" shape="-4.96,16.30 -7.72,14.81 -9.63,13.46 -11.12,11.68 -12.62,8.96"/>
    </edge>
    <edge id=":ring2_1" function="internal">
        <lane id=":ring2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.58" width="4.00" shape="-11.40,18.17 -10.90,15.40 -10.89,13.43 -11.44,11.52 -12.62,8.96"/>
    </edge>
    <edge id=":ring3_0" function="internal">
        <lane id=":ring3_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="10.49" width="4.80" shape="-14.55,-0.23 -14.43,-3.29 -14.65,-5.47 -15.44,-7.51 -17.02,-10.12"/>
    </edge>
    <edge id=":ring3_1" function="internal">
        <lane id=":ring3_1_0" index="0" speed="8.33" length="10.71" width="4.00" shape="-14.55,-0.23 -14.35,-3.35 -13.94,-5.61 -12.91,-7.59 -10.85,-9.85"/>
    </edge>
    <edge id=":ring4_0" function="internal">
        <lane id=":ring4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.34" length="7.75" width="4.00" shape="-11.96,-15.73 -9.83,-14.83 -8.28,-14.19 -6.73,-14.02 -4.59,-14.53"/>
    </edge>
    <edge id=":ring4_1" function="internal">
        <lane id=":ring4_1_0" index="0" speed="8.33" length="7.74" width="4.00" shape="-10.71,-9.99 -9.10,-11.63 -7.97,-12.78 -6.67,-13.66 -4.59,-14.53"/>
    </edge>
    <edge id=":ring5_0" function="internal">
        <lane id=":ring5_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="9.57" width="4.30" shape="-4.40,-14.60 -1.94,-15.86 -0.58,-17.28 0.71,-18.83 2.98,-20.51"/>
    </edge>
    <edge id=":ring5_1" function="internal">
        <lane id=":ring5_1_0" index="0" speed="8.33" length="11.03" width="4.00" shape="-4.40,-14.60 -1.41,-15.58 0.93,-16.04 3.30,-16.02 6.38,-15.52"/>
    </edge>
    <edge id=":ring6_0" function="internal">
        <lane id=":ring6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.06" length="9.78" width="4.00" shape="15.85,-16.58 15.30,-13.77 15.29,-11.76 15.89,-9.82 17.20,-7.27"/>
    </edge>
    <edge id=":ring6_1" function="internal">
        <lane id=":ring6_1_0" index="0" speed="8.33" length="10.95" width="4.00" shape="9.34,-14.49 12.13,-13.06 14.06,-11.70 15.60,-9.94 17.20,-7.27"/>
    </edge>

    <edge id="e0" from="j21" to="j9" priority="1" shape="-47.57,-48.96,0.08 -47.88,-49.36,0.08 -48.19,-49.75,0.08 -48.51,-50.14,0.08 -48.82,-50.52,0.08 -49.14,-50.91,0.08 -49.46,-51.29,0.08 -49.78,-51.68,0.08 -50.10,-52.06,0.08 -50.43,-52.44,0.08 -50.76,-52.82,0.08 -51.08,-53.19,0.08 -51.42,-53.57,0.08 -51.75,-53.94,0.08 -52.08,-54.31,0.08 -52.42,-54.68,0.08 -52.76,-55.05,0.08 -53.10,-55.42,0.08 -53.44,-55.79,0.08 -53.78,-56.15,0.08 -54.12,-56.51,0.08 -54.47,-56.87,0.08 -54.82,-57.23,0.08 -55.17,-57.59,0.08 -55.52,-57.94,0.08 -55.88,-58.30,0.08 -56.23,-58.65,0.08 -56.59,-59.00,0.08 -56.95,-59.35,0.08 -57.31,-59.69,0.08 -58.20,-60.54,0.08 -58.92,-61.24,0.08 -59.63,-61.94,0.08 -59.99,-62.29,0.08 -60.69,-63.00,0.08 -61.39,-63.71,0.08 -62.09,-64.43,0.08 -62.78,-65.16,0.08 -63.12,-65.52,0.08 -63.80,-66.25,0.08 -64.48,-66.99,0.08 -65.15,-67.73,0.08 -65.81,-68.48,0.08 -66.14,-68.86,0.08 -66.80,-69.61,0.08 -67.12,-69.99,0.08 -67.77,-70.75,0.08 -68.41,-71.52,0.08 -69.04,-72.29,0.08 -69.36,-72.68,0.08">
        <lane id="e0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.03" width="3.50" shape="-48.95,-47.89,0.08 -49.26,-48.28,0.08 -49.55,-48.65,0.08 -49.86,-49.03,0.08 -50.17,-49.41,0.08 -50.49,-49.79,0.08 -50.81,-50.17,0.08 -51.13,-50.56,0.08 -51.43,-50.92,0.08 -51.75,-51.29,0.08 -52.08,-51.67,0.08 -52.39,-52.03,0.08 -52.73,-52.40,0.08 -53.06,-52.78,0.08 -53.38,-53.14,0.08 -53.71,-53.50,0.08 -54.05,-53.87,0.08 -54.39,-54.24,0.08 -54.72,-54.60,0.08 -55.05,-54.95,0.08 -55.38,-55.30,0.08 -55.72,-55.65,0.08 -56.07,-56.01,0.08 -56.42,-56.36,0.08 -56.76,-56.70,0.08 -57.12,-57.06,0.08 -57.46,-57.40,0.08 -57.81,-57.75,0.08 -58.16,-58.09,0.08 -58.52,-58.42,0.08 -59.41,-59.28,0.08 -60.14,-59.99,0.08 -60.86,-60.69,0.08 -61.23,-61.05,0.08 -61.94,-61.77,0.08 -62.64,-62.49,0.08 -63.35,-63.22,0.08 -64.05,-63.96,0.08 -64.40,-64.32,0.08 -65.08,-65.06,0.08 -65.77,-65.81,0.08 -66.46,-66.56,0.08 -67.13,-67.33,0.08 -67.46,-67.71,0.08 -68.12,-68.46,0.08 -68.45,-68.86,0.08 -69.11,-69.62,0.08 -69.76,-70.41,0.08 -70.39,-71.18,0.08 -70.61,-71.45,0.08"/>
    </edge>
    <edge id="e0r" from="j9" to="j21" priority="1" shape="-69.36,-72.68,0.08 -69.04,-72.29,0.08 -68.41,-71.52,0.08 -67.77,-70.75,0.08 -67.12,-69.99,0.08 -66.80,-69.61,0.08 -66.14,-68.86,0.08 -65.81,-68.48,0.08 -65.15,-67.73,0.08 -64.48,-66.99,0.08 -63.80,-66.25,0.08 -63.12,-65.52,0.08 -62.78,-65.16,0.08 -62.09,-64.43,0.08 -61.39,-63.71,0.08 -60.69,-63.00,0.08 -59.99,-62.29,0.08 -59.63,-61.94,0.08 -58.92,-61.24,0.08 -58.20,-60.54,0.08 -57.31,-59.69,0.08 -56.95,-59.35,0.08 -56.59,-59.00,0.08 -56.23,-58.65,0.08 -55.88,-58.30,0.08 -55.52,-57.94,0.08 -55.17,-57.59,0.08 -54.82,-57.23,0.08 -54.47,-56.87,0.08 -54.12,-56.51,0.08 -53.78,-56.15,0.08 -53.44,-55.79,0.08 -53.10,-55.42,0.08 -52.76,-55.05,0.08 -52.42,-54.68,0.08 -52.08,-54.31,0.08 -51.75,-53.94,0.08 -51.42,-53.57,0.08 -51.08,-53.19,0.08 -50.76,-52.82,0.08 -50.43,-52.44,0.08 -50.10,-52.06,0.08 -49.78,-51.68,0.08 -49.46,-51.29,0.08 -49.14,-50.91,0.08 -48.82,-50.52,0.08 -48.51,-50.14,0.08 -48.19,-49.75,0.08 -47.88,-49.36,0.08 -47.57,-48.96,0.08">
        <lane id="e0r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.18" width="3.50" shape="-65.20,-75.89,0.08 -64.98,-75.62,0.08 -64.36,-74.86,0.08 -63.76,-74.13,0.08 -63.12,-73.39,0.08 -62.83,-73.05,0.08 -62.19,-72.32,0.08 -61.86,-71.94,0.08 -61.23,-71.23,0.08 -60.60,-70.53,0.08 -59.95,-69.82,0.08 -59.29,-69.11,0.08 -58.96,-68.77,0.08 -58.30,-68.06,0.08 -57.64,-67.38,0.08 -56.95,-66.69,0.08 -56.28,-66.00,0.08 -55.95,-65.69,0.08 -55.25,-64.99,0.08 -54.56,-64.32,0.08 -53.69,-63.49,0.08 -53.32,-63.14,0.08 -52.93,-62.76,0.08 -52.54,-62.39,0.08 -52.17,-62.01,0.08 -51.81,-61.65,0.08 -51.43,-61.28,0.08 -51.06,-60.89,0.08 -50.71,-60.53,0.08 -50.33,-60.14,0.08 -49.96,-59.75,0.08 -49.60,-59.37,0.08 -49.23,-58.97,0.08 -48.89,-58.60,0.08 -48.55,-58.23,0.08 -48.19,-57.83,0.08 -47.83,-57.43,0.08 -47.50,-57.07,0.08 -47.14,-56.66,0.08 -46.79,-56.26,0.08 -46.47,-55.88,0.08 -46.11,-55.47,0.08 -45.74,-55.04,0.08 -45.42,-54.65,0.08 -45.10,-54.27,0.08 -44.76,-53.84,0.08 -44.45,-53.46,0.08 -44.11,-53.05,0.08 -43.75,-52.60,0.08 -43.42,-52.18,0.08"/>
        <lane id="e0r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.18" width="3.50" shape="-67.91,-73.67,0.08 -67.69,-73.40,0.08 -67.06,-72.63,0.08 -66.43,-71.88,0.08 -65.79,-71.12,0.08 -65.48,-70.76,0.08 -64.82,-70.01,0.08 -64.49,-69.63,0.08 -63.84,-68.90,0.08 -63.19,-68.17,0.08 -62.52,-67.44,0.08 -61.84,-66.72,0.08 -61.51,-66.36,0.08 -60.83,-65.64,0.08 -60.14,-64.93,0.08 -59.44,-64.23,0.08 -58.75,-63.53,0.08 -58.40,-63.19,0.08 -57.70,-62.49,0.08 -56.99,-61.80,0.08 -56.10,-60.96,0.08 -55.74,-60.61,0.08 -55.37,-60.25,0.08 -55.00,-59.90,0.08 -54.64,-59.54,0.08 -54.28,-59.18,0.08 -53.92,-58.82,0.08 -53.57,-58.45,0.08 -53.22,-58.09,0.08 -52.86,-57.72,0.08 -52.51,-57.35,0.08 -52.16,-56.98,0.08 -51.81,-56.60,0.08 -51.47,-56.23,0.08 -51.13,-55.86,0.08 -50.78,-55.48,0.08 -50.44,-55.10,0.08 -50.11,-54.74,0.08 -49.77,-54.35,0.08 -49.44,-53.97,0.08 -49.11,-53.59,0.08 -48.77,-53.20,0.08 -48.43,-52.80,0.08 -48.11,-52.41,0.08 -47.79,-52.03,0.08 -47.47,-51.63,0.08 -47.16,-51.25,0.08 -46.83,-50.85,0.08 -46.50,-50.44,0.08 -46.19,-50.03,0.08"/>
    </edge>
    <edge id="e10r" from="j21" to="j24" priority="1" shape="-44.99,-45.57,0.08 -43.96,-44.21,0.08 -43.05,-43.02,0.08 -42.44,-42.23,0.08 -40.22,-39.33,0.08 -39.60,-38.54,0.08 -38.99,-37.76,0.08 -38.37,-36.97,0.08 -38.05,-36.58,0.08 -37.43,-35.80,0.08 -37.11,-35.41,0.08 -36.48,-34.64,0.08 -36.16,-34.25,0.08 -35.62,-33.61,0.08">
        <lane id="e10r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.01" width="3.50" shape="-40.80,-48.74,0.08 -39.78,-47.39,0.08 -38.89,-46.22,0.08 -38.27,-45.42,0.08 -36.06,-42.53,0.08 -35.47,-41.78,0.08 -34.86,-41.00,0.08 -34.26,-40.24,0.08 -33.96,-39.87,0.08 -33.34,-39.09,0.08 -33.05,-38.74,0.08 -32.42,-37.97,0.08 -32.13,-37.61,0.08 -31.61,-37.00,0.08"/>
        <lane id="e10r_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.01" width="3.50" shape="-43.59,-46.63,0.08 -42.57,-45.27,0.08 -41.66,-44.09,0.08 -41.05,-43.29,0.08 -38.83,-40.40,0.08 -38.22,-39.62,0.08 -37.61,-38.84,0.08 -37.00,-38.06,0.08 -36.69,-37.68,0.08 -36.07,-36.90,0.08 -35.76,-36.52,0.08 -35.13,-35.75,0.08 -34.82,-35.37,0.08 -34.28,-34.74,0.08"/>
    </edge>
    <edge id="e11r" from="j4" to="ring4" priority="1" spreadType="center" shape="-13.83,-16.62 -13.65,-16.50 -13.26,-16.25 -13.04,-16.18 -12.61,-15.98 -12.20,-15.82 -11.79,-15.67 -11.37,-15.53 -10.95,-15.41 -10.52,-15.30 -10.10,-15.19 -9.68,-15.10 -9.25,-15.01 -8.84,-14.94 -8.41,-14.87 -6.97,-13.22">
        <lane id="e11r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.27" width="4.60" shape="-13.14,-16.21 -13.04,-16.18 -12.61,-15.98 -12.20,-15.82 -11.96,-15.73"/>
    </edge>
    <edge id="e12" from="j13" to="j22" priority="1" shape="58.69,55.52,0.08 57.18,53.48,0.08 56.88,53.08,0.08 56.28,52.28,0.08 55.68,51.48,0.08 55.37,51.09,0.08 54.76,50.29,0.08 54.15,49.50,0.08 53.53,48.72,0.08 53.22,48.32,0.08 51.84,46.58,0.08 50.59,45.01,0.08 49.97,44.23,0.08 49.03,43.07,0.08 48.40,42.29,0.08">
        <lane id="e12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.16" width="4.00" shape="56.18,55.49,0.08 55.57,54.67,0.08 55.28,54.28,0.08 54.68,53.48,0.08 54.09,52.69,0.08 53.79,52.31,0.08 53.17,51.51,0.08 52.58,50.73,0.08 51.96,49.96,0.08 51.65,49.56,0.08 50.27,47.82,0.08 49.03,46.26,0.08 48.41,45.48,0.08 47.48,44.33,0.08 46.84,43.55,0.08"/>
    </edge>
    <edge id="e12r" from="j22" to="j13" priority="1" shape="48.40,42.29,0.08 49.03,43.07,0.08 49.97,44.23,0.08 50.59,45.01,0.08 51.84,46.58,0.08 53.22,48.32,0.08 53.53,48.72,0.08 54.15,49.50,0.08 54.76,50.29,0.08 55.37,51.09,0.08 55.68,51.48,0.08 56.28,52.28,0.08 56.88,53.08,0.08 57.18,53.48,0.08 58.69,55.52,0.08">
        <lane id="e12r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.39" width="4.98" shape="50.34,40.73,0.08 50.97,41.50,0.08 51.91,42.67,0.08 52.54,43.46,0.08 53.79,45.03,0.08 55.17,46.78,0.08 55.49,47.18,0.08 56.11,47.96,0.08 56.74,48.77,0.08 57.34,49.57,0.08 57.66,49.97,0.08 58.27,50.79,0.08 58.87,51.59,0.08 59.18,52.00,0.08 59.81,52.85,0.08"/>
    </edge>
    <edge id="e13" from="j8" to="j14" priority="1">
        <lane id="e13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.90" width="4.12" shape="161.32,204.14,0.08 155.33,193.86,0.08"/>
    </edge>
    <edge id="e13r" from="j14" to="j8" priority="1">
        <lane id="e13r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.90" width="4.47" shape="159.05,191.69,0.08 165.03,201.98,0.08"/>
    </edge>
    <edge id="e14" from="j10" to="j9" priority="1" shape="-294.90,-327.06,0.08 -84.68,-90.77,0.08 -83.35,-89.27,0.08 -82.69,-88.52,0.08 -81.71,-87.39,0.08 -81.05,-86.64,0.08 -80.07,-85.50,0.08 -79.09,-84.37,0.08 -78.44,-83.61,0.08 -77.79,-82.85,0.08 -76.25,-81.03,0.08 -75.61,-80.26,0.08 -74.64,-79.11,0.08 -73.36,-77.58,0.08 -72.41,-76.42,0.08 -71.77,-75.65,0.08 -71.14,-74.87,0.08 -70.51,-74.10,0.08 -69.36,-72.68,0.08">
        <lane id="e14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.98" width="3.50" shape="-290.98,-330.55,0.08 -80.76,-94.26,0.08 -79.42,-92.75,0.08 -78.73,-91.97,0.08 -77.75,-90.84,0.08 -77.08,-90.08,0.08 -76.10,-88.93,0.08 -75.11,-87.80,0.08 -74.45,-87.02,0.08 -73.79,-86.25,0.08 -72.23,-84.41,0.08 -71.59,-83.63,0.08 -70.62,-82.49,0.08 -69.32,-80.93,0.08 -68.36,-79.76,0.08 -67.71,-78.98,0.08 -67.07,-78.18,0.08 -66.44,-77.41,0.08 -65.38,-76.10,0.08"/>
        <lane id="e14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.98" width="3.50" shape="-293.59,-328.22,0.08 -83.37,-91.93,0.08 -82.04,-90.43,0.08 -81.37,-89.67,0.08 -80.39,-88.54,0.08 -79.73,-87.79,0.08 -78.75,-86.64,0.08 -77.76,-85.51,0.08 -77.11,-84.75,0.08 -76.46,-83.98,0.08 -74.91,-82.16,0.08 -74.27,-81.38,0.08 -73.30,-80.24,0.08 -72.01,-78.70,0.08 -71.06,-77.53,0.08 -70.42,-76.76,0.08 -69.78,-75.97,0.08 -69.15,-75.20,0.08 -68.10,-73.90,0.08"/>
    </edge>
    <edge id="e14r" from="j9" to="j10" priority="1" shape="-69.36,-72.68,0.08 -70.51,-74.10,0.08 -71.14,-74.87,0.08 -71.77,-75.65,0.08 -72.41,-76.42,0.08 -73.36,-77.58,0.08 -74.64,-79.11,0.08 -75.61,-80.26,0.08 -76.25,-81.03,0.08 -77.79,-82.85,0.08 -78.44,-83.61,0.08 -79.09,-84.37,0.08 -80.07,-85.50,0.08 -81.05,-86.64,0.08 -81.71,-87.39,0.08 -82.69,-88.52,0.08 -83.35,-89.27,0.08 -84.68,-90.77,0.08 -294.90,-327.06,0.08">
        <lane id="e14r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="339.74" width="3.50" shape="-70.82,-71.70,0.08 -71.87,-73.00,0.08 -72.50,-73.77,0.08 -73.12,-74.54,0.08 -73.76,-75.31,0.08 -74.71,-76.46,0.08 -75.98,-77.98,0.08 -76.95,-79.14,0.08 -77.59,-79.90,0.08 -79.12,-81.72,0.08 -79.77,-82.47,0.08 -80.42,-83.23,0.08 -81.39,-84.36,0.08 -82.37,-85.49,0.08 -83.03,-86.24,0.08 -84.01,-87.37,0.08 -84.66,-88.11,0.08 -85.99,-89.61,0.08 -296.21,-325.90,0.08"/>
    </edge>
    <edge id="e15r" from="j26" to="j23" priority="1" shape="27.47,-50.64,0.04 29.53,-54.97,0.04 30.18,-56.32,0.04 30.83,-57.67,0.04 31.27,-58.57,0.04 31.71,-59.47,0.04 32.59,-61.26,0.04 33.04,-62.16,0.04 35.66,-67.41,0.04">
        <lane id="e15r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.71" width="4.00" shape="25.66,-51.50,0.04 27.72,-55.83,0.04 28.38,-57.19,0.04 29.03,-58.54,0.04 29.47,-59.45,0.04 29.91,-60.35,0.04 30.80,-62.15,0.04 31.25,-63.05,0.04 33.88,-68.31,0.04"/>
    </edge>
    <edge id="e16" from="j25" to="j0" priority="1" shape="-28.96,63.27 -29.43,64.09 -29.68,64.53 -30.18,65.39 -30.68,66.25 -31.19,67.11 -31.45,67.54 -31.97,68.40 -32.23,68.82 -32.76,69.68 -33.02,70.10 -34.18,71.94 -34.97,73.22 -35.49,74.07 -36.01,74.92 -36.53,75.78 -37.05,76.64 -37.82,77.92 -38.33,78.78 -38.84,79.64 -39.34,80.51 -161.12,290.18">
        <lane id="e16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="262.46" width="3.50" shape="-27.44,64.14 -27.91,64.96 -28.16,65.40 -28.67,66.27 -29.17,67.14 -29.69,68.01 -29.95,68.45 -30.48,69.31 -30.74,69.74 -31.27,70.60 -31.54,71.03 -32.70,72.87 -33.48,74.14 -34.00,74.98 -34.51,75.83 -35.03,76.69 -35.55,77.54 -36.32,78.82 -36.82,79.67 -37.33,80.52 -37.82,81.39 -159.53,290.93"/>
    </edge>
    <edge id="e16r" from="j0" to="j25" priority="1" shape="-161.12,290.18 -39.34,80.51 -38.84,79.64 -38.33,78.78 -37.82,77.92 -37.05,76.64 -36.53,75.78 -36.01,74.92 -35.49,74.07 -34.97,73.22 -34.18,71.94 -33.02,70.10 -32.76,69.68 -32.23,68.82 -31.97,68.40 -31.45,67.54 -31.19,67.11 -30.68,66.25 -30.18,65.39 -29.68,64.53 -29.43,64.09 -28.96,63.27">
        <lane id="e16r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="262.44" width="3.50" shape="-162.56,289.17 -40.85,79.63 -40.35,78.76 -39.84,77.89 -39.32,77.02 -38.55,75.74 -38.03,74.87 -37.51,74.01 -36.98,73.16 -36.46,72.30 -35.66,71.01 -34.50,69.17 -34.25,68.76 -33.72,67.90 -33.46,67.49 -32.95,66.63 -32.69,66.21 -32.19,65.36 -31.69,64.51 -31.20,63.66 -30.95,63.22 -30.48,62.40"/>
    </edge>
    <edge id="e17" from="j18" to="j21" priority="1" shape="-20.84,-17.51,0.08 -25.50,-21.92,0.08 -25.86,-22.27,0.08 -26.22,-22.62,0.08 -26.57,-22.97,0.08 -26.93,-23.32,0.08 -27.28,-23.67,0.08 -27.63,-24.03,0.08 -27.98,-24.39,0.08 -28.33,-24.75,0.08 -28.67,-25.11,0.08 -29.02,-25.47,0.08 -29.36,-25.84,0.08 -29.70,-26.21,0.08 -30.04,-26.58,0.08 -30.37,-26.95,0.08 -30.70,-27.32,0.08 -31.04,-27.69,0.08 -31.36,-28.07,0.08 -31.69,-28.45,0.08 -32.02,-28.83,0.08 -32.34,-29.21,0.08 -33.00,-30.00,0.08 -33.64,-30.77,0.08 -33.96,-31.15,0.08 -34.59,-31.93,0.08 -35.22,-32.71,0.08 -35.84,-33.49,0.08 -36.46,-34.28,0.08 -36.77,-34.67,0.08 -37.38,-35.46,0.08 -37.68,-35.86,0.08 -38.29,-36.66,0.08 -41.63,-41.12,0.08 -44.99,-45.57,0.08">
        <lane id="e17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.70" width="4.19" shape="-22.83,-16.50,0.08 -26.94,-20.40,0.08 -27.32,-20.77,0.08 -27.69,-21.13,0.08 -28.04,-21.48,0.08 -28.40,-21.83,0.08 -28.77,-22.20,0.08 -29.13,-22.57,0.08 -29.48,-22.93,0.08 -29.84,-23.30,0.08 -30.18,-23.66,0.08 -30.54,-24.03,0.08 -30.90,-24.42,0.08 -31.24,-24.79,0.08 -31.59,-25.17,0.08 -31.93,-25.56,0.08 -32.25,-25.91,0.08 -32.61,-26.31,0.08 -32.95,-26.71,0.08 -33.27,-27.08,0.08 -33.61,-27.47,0.08 -33.95,-27.86,0.08 -34.61,-28.66,0.08 -35.25,-29.43,0.08 -35.58,-29.82,0.08 -36.22,-30.61,0.08 -36.85,-31.40,0.08 -37.48,-32.19,0.08 -38.11,-32.98,0.08 -38.42,-33.38,0.08 -39.04,-34.19,0.08 -39.35,-34.59,0.08 -39.97,-35.40,0.08 -43.30,-39.86,0.08 -46.66,-44.31,0.08"/>
    </edge>
    <edge id="e18r" from="j20" to="j17" priority="1" shape="-4.42,-23.72,0.08 -2.45,-24.08,0.08 -1.97,-24.20,0.08 -1.48,-24.32,0.08 -1.00,-24.45,0.08 -0.52,-24.59,0.08 -0.04,-24.74,0.08 0.43,-24.89,0.08 0.91,-25.06,0.08 1.38,-25.23,0.08 2.27,-25.58,0.08 2.73,-25.76,0.08 3.19,-25.95,0.08 3.66,-26.13,0.08 4.12,-26.33,0.08 4.58,-26.52,0.08 5.04,-26.72,0.08 5.50,-26.91,0.08 5.96,-27.12,0.08 6.41,-27.32,0.08 7.88,-27.99,0.08">
        <lane id="e18r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.32" width="5.31" shape="-3.36,-26.61,0.08 -2.96,-26.69,0.08 -2.61,-26.78,0.08 -2.14,-26.89,0.08 -1.72,-27.01,0.08 -1.29,-27.13,0.08 -0.84,-27.27,0.08 -0.42,-27.41,0.08 0.02,-27.56,0.08 0.43,-27.71,0.08 1.30,-28.05,0.08 1.74,-28.22,0.08 2.21,-28.42,0.08 2.66,-28.59,0.08 3.08,-28.77,0.08 3.54,-28.96,0.08 4.00,-29.16,0.08 4.44,-29.34,0.08 4.87,-29.54,0.08 5.39,-29.77,0.08"/>
    </edge>
    <edge id="e19" from="j15" to="ring1" priority="1" spreadType="center" shape="22.61,20.77 21.50,19.91 19.97,18.72 17.53,16.82 16.69,19.76 16.31,19.65 16.01,19.60 15.72,19.55 15.43,19.51 15.16,19.47 14.89,19.43 14.62,19.39 14.37,19.35 14.11,19.32 13.86,19.28 13.61,19.25 13.36,19.22 13.11,19.20 12.93,19.18 12.71,19.17 12.49,19.16 12.28,19.16 12.07,19.16 11.86,19.17 11.65,19.19 11.44,19.21 11.23,19.25 11.02,19.29 10.81,19.34 10.61,19.40 10.34,19.50 9.69,19.56 9.44,19.66 8.83,19.88 8.13,20.11 7.43,20.31 6.16,17.56">
        <lane id="e19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.80" width="5.74" shape="22.01,20.31 21.50,19.91 19.97,18.72 17.53,16.82 16.69,19.76 16.31,19.65 16.01,19.60 15.72,19.55 15.43,19.51 15.16,19.47 14.89,19.43 14.62,19.39 14.37,19.35 14.11,19.32 13.86,19.28 13.61,19.25 13.36,19.22 13.11,19.20 12.93,19.18 12.67,19.17"/>
    </edge>
    <edge id="e1r" from="j2" to="j22" priority="1" shape="37.97,29.13,0.08 38.30,29.51,0.08 38.62,29.89,0.08 38.95,30.27,0.08 39.27,30.65,0.08 39.59,31.04,0.08 39.90,31.43,0.08 40.22,31.81,0.08 40.53,32.21,0.08 40.84,32.60,0.08 41.14,32.99,0.08 41.45,33.39,0.08 41.75,33.79,0.08 43.47,36.07,0.08 44.07,36.87,0.08 44.38,37.26,0.08 44.99,38.05,0.08 45.30,38.45,0.08 45.75,39.02,0.08">
        <lane id="e1r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="12.55" width="4.50" shape="39.77,27.77,0.08 40.01,28.05,0.08 40.33,28.43,0.08 40.66,28.81,0.08 41.00,29.21,0.08 41.34,29.63,0.08 41.64,30.01,0.08 41.97,30.40,0.08 42.30,30.82,0.08 42.61,31.21,0.08 42.92,31.61,0.08 43.24,32.03,0.08 43.55,32.44,0.08 45.27,34.72,0.08 45.86,35.50,0.08 46.15,35.88,0.08 46.77,36.67,0.08 47.07,37.06,0.08 47.52,37.63,0.08"/>
    </edge>
    <edge id="e2" from="j0" to="j1" priority="1" shape="-161.12,290.18 -161.53,290.87 -162.03,291.74 -162.29,292.16 -162.81,293.02 -163.07,293.45 -163.59,294.30 -163.86,294.72 -172.07,307.80">
        <lane id="e2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.64" width="3.50" shape="-159.69,291.20 -160.02,291.75 -160.52,292.63 -160.80,293.07 -161.31,293.93 -161.58,294.36 -162.10,295.22 -162.38,295.66 -170.59,308.73"/>
    </edge>
    <edge id="e21r" from="j23" to="j12" priority="1" shape="35.66,-67.41,0.04 34.90,-65.91,0.04 34.24,-64.56,0.04 33.80,-63.67,0.04 32.92,-61.87,0.04 32.49,-60.97,0.04 31.62,-59.16,0.04 31.19,-58.26,0.04 30.55,-56.91,0.04 29.70,-55.10,0.04 29.28,-54.19,0.04 28.44,-52.37,0.04 28.02,-51.46,0.04 27.61,-50.55,0.04 23.76,-42.08,0.04 23.34,-41.17,0.04 22.53,-39.34,0.04 22.12,-38.43,0.04 21.51,-37.06,0.04 21.01,-35.91,0.04">
        <lane id="e21r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="34.63" width="4.00" shape="37.44,-66.51,0.04 36.69,-65.02,0.04 36.04,-63.68,0.04 35.60,-62.79,0.04 34.72,-61.00,0.04 34.29,-60.10,0.04 33.42,-58.29,0.04 33.00,-57.40,0.04 32.36,-56.06,0.04 31.51,-54.25,0.04 31.10,-53.35,0.04 30.26,-51.53,0.04 29.84,-50.63,0.04 29.43,-49.72,0.04 25.58,-41.25,0.04 25.16,-40.35,0.04 24.36,-38.53,0.04 23.95,-37.61,0.04 23.34,-36.25,0.04 22.84,-35.11,0.04"/>
    </edge>
    <edge id="e22" from="ring1" to="j3" priority="1" spreadType="center" shape="6.16,17.56 6.72,20.52 5.98,21.11 5.66,21.17 5.39,21.22 5.12,21.27 4.84,21.33 4.56,21.40 4.29,21.46 4.01,21.53 3.73,21.61 3.44,21.70 3.16,21.79 2.88,21.89 2.59,21.99 2.31,22.11 2.03,22.23 1.74,22.36 1.46,22.50 1.18,22.65 0.91,22.82 0.63,22.99 0.35,23.19 -0.11,23.57 -0.45,23.86 -0.79,24.16 -1.12,24.46 -1.59,24.91 -4.13,22.99 -4.38,23.32 -4.66,23.71 -4.94,24.11 -5.21,24.51 -5.48,24.91 -5.75,25.31 -6.01,25.71 -6.26,26.11 -6.51,26.52 -6.77,26.93 -7.00,27.33 -7.20,27.69">
        <lane id="e22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="10.78" width="4.00" shape="-0.12,23.58 -0.45,23.86 -0.79,24.16 -1.12,24.46 -1.59,24.91 -4.13,22.99 -4.38,23.32 -4.66,23.71 -4.94,24.11 -5.21,24.51 -5.48,24.91 -5.75,25.31 -6.01,25.71 -6.26,26.11 -6.51,26.52 -6.77,26.93 -7.00,27.33 -7.20,27.69"/>
    </edge>
    <edge id="e23" from="j11" to="j10" priority="1">
        <lane id="e23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-294.72,-334.75,0.08 -291.08,-330.66,0.08"/>
        <lane id="e23_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-297.33,-332.42,0.08 -293.69,-328.34,0.08"/>
    </edge>
    <edge id="e23r" from="j10" to="j11" priority="1">
        <lane id="e23r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.47" width="3.50" shape="-296.31,-326.01,0.08 -299.95,-330.10,0.08"/>
    </edge>
    <edge id="e24r" from="j12" to="j16" priority="1" shape="21.01,-35.90,0.04 20.61,-34.98,0.04 20.21,-34.06,0.04 19.56,-32.56,0.04 16.51,-25.41,0.04">
        <lane id="e24r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="11.40" width="4.00" shape="22.84,-35.10,0.04 22.44,-34.18,0.04 22.04,-33.26,0.04 21.40,-31.77,0.04 18.35,-24.63,0.04"/>
    </edge>
    <edge id="e25" from="j14" to="j13" priority="1" shape="157.04,192.69,0.08 155.85,190.66,0.08 155.09,189.36,0.08 154.58,188.50,0.08 154.07,187.64,0.08 153.31,186.35,0.08 152.28,184.64,0.08 151.50,183.36,0.08 150.46,181.65,0.08 149.93,180.80,0.08 149.41,179.95,0.08 148.88,179.10,0.08 148.35,178.25,0.08 147.82,177.40,0.08 146.75,175.71,0.08 146.22,174.86,0.08 145.41,173.60,0.08 144.33,171.92,0.08 143.79,171.08,0.08 142.97,169.82,0.08 142.42,168.98,0.08 141.87,168.15,0.08 141.32,167.31,0.08 140.77,166.48,0.08 140.22,165.65,0.08 139.10,163.99,0.08 138.54,163.16,0.08 137.98,162.33,0.08 137.42,161.50,0.08 136.57,160.26,0.08 136.01,159.44,0.08 135.44,158.62,0.08 134.87,157.79,0.08 134.01,156.56,0.08 133.15,155.34,0.08 132.57,154.52,0.08 131.71,153.29,0.08 130.54,151.67,0.08 129.96,150.86,0.08 129.38,150.04,0.08 128.79,149.23,0.08 127.91,148.02,0.08 127.02,146.81,0.08 126.42,146.01,0.08 125.53,144.80,0.08 124.64,143.60,0.08 124.04,142.80,0.08 123.43,142.00,0.08 122.53,140.81,0.08 121.92,140.01,0.08 121.32,139.21,0.08 120.40,138.02,0.08 119.18,136.44,0.08 102.73,115.31,0.08 101.81,114.12,0.08 100.59,112.54,0.08 99.99,111.74,0.08 99.38,110.95,0.08 98.47,109.75,0.08 97.87,108.95,0.08 96.97,107.75,0.08 95.78,106.15,0.08 95.18,105.34,0.08 94.29,104.14,0.08 58.69,55.52,0.08">
        <lane id="e25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.04" width="4.12" shape="155.19,193.60,0.08 154.07,191.70,0.08 153.31,190.40,0.08 152.81,189.55,0.08 152.30,188.69,0.08 151.54,187.41,0.08 150.52,185.71,0.08 149.74,184.43,0.08 148.70,182.73,0.08 148.18,181.88,0.08 147.66,181.03,0.08 147.13,180.19,0.08 146.60,179.34,0.08 146.08,178.50,0.08 145.01,176.81,0.08 144.48,175.96,0.08 143.68,174.71,0.08 142.60,173.03,0.08 142.06,172.20,0.08 141.24,170.95,0.08 140.70,170.11,0.08 140.15,169.28,0.08 139.60,168.44,0.08 139.05,167.62,0.08 138.51,166.80,0.08 137.39,165.14,0.08 136.83,164.31,0.08 136.27,163.48,0.08 135.72,162.66,0.08 134.87,161.42,0.08 134.31,160.61,0.08 133.75,159.79,0.08 133.18,158.96,0.08 132.32,157.74,0.08 131.47,156.53,0.08 130.88,155.70,0.08 130.03,154.49,0.08 128.87,152.87,0.08 128.28,152.05,0.08 127.71,151.24,0.08 127.12,150.44,0.08 126.25,149.24,0.08 125.37,148.04,0.08 124.77,147.24,0.08 123.87,146.02,0.08 122.99,144.83,0.08 122.40,144.04,0.08 121.79,143.25,0.08 120.89,142.06,0.08 120.28,141.25,0.08 119.68,140.46,0.08 118.77,139.28,0.08 117.55,137.70,0.08 101.10,116.58,0.08 100.18,115.38,0.08 98.95,113.79,0.08 98.35,112.99,0.08 97.74,112.20,0.08 96.83,110.99,0.08 96.22,110.19,0.08 95.32,108.98,0.08 94.13,107.38,0.08 93.53,106.57,0.08 92.63,105.36,0.08 57.91,57.95,0.08"/>
    </edge>
    <edge id="e25r" from="j13" to="j14" priority="1" shape="58.69,55.52,0.08 94.29,104.14,0.08 95.18,105.34,0.08 95.78,106.15,0.08 96.97,107.75,0.08 97.87,108.95,0.08 98.47,109.75,0.08 99.38,110.95,0.08 99.99,111.74,0.08 100.59,112.54,0.08 101.81,114.12,0.08 102.73,115.31,0.08 119.18,136.44,0.08 120.40,138.02,0.08 121.32,139.21,0.08 121.92,140.01,0.08 122.53,140.81,0.08 123.43,142.00,0.08 124.04,142.80,0.08 124.64,143.60,0.08 125.53,144.80,0.08 126.42,146.01,0.08 127.02,146.81,0.08 127.91,148.02,0.08 128.79,149.23,0.08 129.38,150.04,0.08 129.96,150.86,0.08 130.54,151.67,0.08 131.71,153.29,0.08 132.57,154.52,0.08 133.15,155.34,0.08 134.01,156.56,0.08 134.87,157.79,0.08 135.44,158.62,0.08 136.01,159.44,0.08 136.57,160.26,0.08 137.42,161.50,0.08 137.98,162.33,0.08 138.54,163.16,0.08 139.10,163.99,0.08 140.22,165.65,0.08 140.77,166.48,0.08 141.32,167.31,0.08 141.87,168.15,0.08 142.42,168.98,0.08 142.97,169.82,0.08 143.79,171.08,0.08 144.33,171.92,0.08 145.41,173.60,0.08 146.22,174.86,0.08 146.75,175.71,0.08 147.82,177.40,0.08 148.35,178.25,0.08 148.88,179.10,0.08 149.41,179.95,0.08 149.93,180.80,0.08 150.46,181.65,0.08 151.50,183.36,0.08 152.28,184.64,0.08 153.31,186.35,0.08 154.07,187.64,0.08 154.58,188.50,0.08 155.09,189.36,0.08 155.85,190.66,0.08 157.04,192.69,0.08">
        <lane id="e25r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="167.47" width="4.47" shape="61.38,55.41,0.08 96.09,102.82,0.08 96.98,104.01,0.08 97.57,104.82,0.08 98.76,106.41,0.08 99.66,107.61,0.08 100.25,108.40,0.08 101.16,109.59,0.08 101.77,110.39,0.08 102.37,111.18,0.08 103.58,112.75,0.08 104.49,113.94,0.08 120.94,135.07,0.08 122.17,136.65,0.08 123.10,137.85,0.08 123.70,138.66,0.08 124.31,139.46,0.08 125.21,140.65,0.08 125.82,141.45,0.08 126.43,142.26,0.08 127.33,143.47,0.08 128.22,144.68,0.08 128.82,145.48,0.08 129.71,146.70,0.08 130.60,147.91,0.08 131.20,148.74,0.08 131.78,149.56,0.08 132.35,150.36,0.08 133.53,151.99,0.08 134.40,153.24,0.08 134.98,154.05,0.08 135.84,155.28,0.08 136.71,156.52,0.08 137.28,157.35,0.08 137.85,158.17,0.08 138.41,159.00,0.08 139.27,160.24,0.08 139.83,161.08,0.08 140.39,161.91,0.08 140.95,162.74,0.08 142.08,164.41,0.08 142.63,165.25,0.08 143.19,166.08,0.08 143.74,166.92,0.08 144.29,167.75,0.08 144.84,168.60,0.08 145.67,169.87,0.08 146.21,170.71,0.08 147.29,172.39,0.08 148.11,173.66,0.08 148.64,174.52,0.08 149.71,176.21,0.08 150.25,177.07,0.08 150.78,177.92,0.08 151.31,178.78,0.08 151.83,179.63,0.08 152.37,180.48,0.08 153.41,182.20,0.08 154.19,183.48,0.08 155.23,185.20,0.08 155.99,186.50,0.08 156.50,187.36,0.08 157.02,188.23,0.08 157.78,189.53,0.08 158.89,191.43,0.08"/>
    </edge>
    <edge id="e26" from="j22" to="j15" priority="1" shape="45.73,39.04,0.08 45.33,38.56,0.08 45.00,38.18,0.08 44.35,37.42,0.08 43.70,36.67,0.08 43.37,36.29,0.08 42.70,35.54,0.08 42.03,34.80,0.08 41.36,34.06,0.08 40.68,33.33,0.08 40.00,32.60,0.08 39.31,31.87,0.08 38.61,31.15,0.08 37.91,30.44,0.08 37.21,29.73,0.08 36.45,28.98,0.08 36.10,28.63,0.08 35.74,28.28,0.08 35.38,27.93,0.08 35.02,27.58,0.08 34.66,27.24,0.08 34.30,26.89,0.08 33.93,26.55,0.08 33.56,26.21,0.08 33.20,25.87,0.08 32.83,25.53,0.08 32.46,25.20,0.08 32.09,24.86,0.08 31.71,24.53,0.08 31.34,24.20,0.08 30.96,23.87,0.08 30.59,23.54,0.08 30.21,23.22,0.08 29.83,22.89,0.08 29.45,22.57,0.08 29.06,22.24,0.08 28.68,21.92,0.08 28.29,21.61,0.08 27.91,21.29,0.08 27.52,20.97,0.08 27.13,20.66,0.08 26.74,20.35,0.08 26.35,20.04,0.08 25.56,19.42,0.08">
        <lane id="e26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="26.99" width="4.30" shape="44.08,40.42,0.08 43.69,39.95,0.08 43.37,39.58,0.08 42.72,38.82,0.08 42.08,38.08,0.08 41.76,37.71,0.08 41.10,36.98,0.08 40.44,36.24,0.08 39.78,35.51,0.08 39.11,34.80,0.08 38.43,34.07,0.08 37.76,33.36,0.08 37.07,32.65,0.08 36.38,31.95,0.08 35.69,31.25,0.08 34.94,30.51,0.08 34.59,30.16,0.08 34.24,29.82,0.08 33.88,29.47,0.08 33.53,29.13,0.08 33.17,28.79,0.08 32.82,28.45,0.08 32.48,28.13,0.08 32.09,27.78,0.08 31.73,27.44,0.08 31.39,27.12,0.08 31.02,26.79,0.08 30.66,26.46,0.08 30.29,26.14,0.08 29.92,25.81,0.08 29.54,25.48,0.08 29.18,25.16,0.08 28.81,24.85,0.08 28.43,24.52,0.08 28.06,24.21,0.08 27.67,23.88,0.08 27.32,23.58,0.08 26.93,23.27,0.08 26.54,22.94,0.08 26.17,22.64,0.08 25.79,22.34,0.08 25.40,22.03,0.08 25.02,21.73,0.08 24.82,21.57,0.08"/>
    </edge>
    <edge id="e27r" from="j25" to="j7" priority="1" shape="-15.43,34.93 -15.03,34.01 -14.63,33.10 -14.24,32.18 -12.06,27.02">
        <lane id="e27r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.58" width="4.00" shape="-17.26,34.13 -16.86,33.21 -16.47,32.31 -16.08,31.40 -13.90,26.24"/>
    </edge>
    <edge id="e28r" from="j19" to="j26" priority="1" shape="14.37,-26.06,0.04 14.85,-26.94,0.04">
        <lane id="e28r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.40" width="4.30" shape="12.48,-27.09,0.04 12.67,-27.44,0.04"/>
    </edge>
    <edge id="e29r" from="j16" to="ring6" priority="1" spreadType="center" shape="18.29,-24.49 18.15,-24.15 17.95,-23.69 17.78,-23.26 17.60,-22.81 17.40,-22.32 17.22,-21.88 17.05,-21.43 16.87,-20.96 16.69,-20.52 16.52,-20.05 16.34,-19.58 16.18,-19.13 16.02,-18.68 15.86,-18.21 16.07,-17.55 15.96,-17.06 15.85,-16.58 15.74,-16.11 15.65,-15.65 15.57,-15.20 15.52,-14.80 15.48,-14.40 15.46,-14.01 15.46,-13.61 15.47,-13.22 15.49,-12.83 14.27,-11.16">
        <lane id="e29r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.42" width="4.00" shape="18.29,-24.49 18.15,-24.15 17.95,-23.69 17.78,-23.26 17.60,-22.81 17.40,-22.32 17.22,-21.88 17.05,-21.43 16.87,-20.96 16.69,-20.52 16.52,-20.05 16.34,-19.58 16.18,-19.13 16.02,-18.68 15.86,-18.21 16.07,-17.55 15.96,-17.06 15.85,-16.58"/>
    </edge>
    <edge id="e2r" from="j1" to="j0" priority="1" shape="-172.07,307.80 -163.86,294.72 -163.59,294.30 -163.07,293.45 -162.81,293.02 -162.29,292.16 -162.03,291.74 -161.53,290.87 -161.12,290.18">
        <lane id="e2r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.56" width="3.50" shape="-173.55,306.87 -165.34,293.79 -165.08,293.38 -164.56,292.54 -164.31,292.11 -163.78,291.25 -163.54,290.85 -163.04,289.99 -162.70,289.41"/>
    </edge>
    <edge id="e3" from="j6" to="j2" priority="1" shape="26.92,17.85,0.08 27.62,18.45,0.08 28.37,19.11,0.08 29.15,19.79,0.08 29.52,20.12,0.08 29.89,20.46,0.08 30.25,20.80,0.08 30.61,21.15,0.08 30.96,21.50,0.08 31.32,21.86,0.08 31.66,22.22,0.08 33.18,23.82,0.08 33.52,24.18,0.08 34.20,24.92,0.08 34.88,25.65,0.08 35.21,26.02,0.08 35.88,26.76,0.08 36.55,27.51,0.08 37.21,28.26,0.08 37.97,29.13,0.08">
        <lane id="e3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.24" width="4.50" shape="28.95,16.63,0.08 29.10,16.75,0.08 29.85,17.42,0.08 30.63,18.10,0.08 31.03,18.45,0.08 31.42,18.81,0.08 31.81,19.18,0.08 32.19,19.55,0.08 32.55,19.91,0.08 32.93,20.29,0.08 33.29,20.67,0.08 34.81,22.27,0.08 35.17,22.65,0.08 35.85,23.39,0.08 36.54,24.13,0.08 36.88,24.51,0.08 37.55,25.26,0.08 38.23,26.02,0.08 38.90,26.78,0.08 39.57,27.54,0.08"/>
    </edge>
    <edge id="e30r" from="j17" to="j26" priority="1" shape="7.88,-27.99,0.08 9.71,-28.87,0.08 9.84,-28.94,0.08">
        <lane id="e30r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="0.54" width="4.96" shape="8.18,-30.89,0.08 8.67,-31.12,0.08"/>
    </edge>
    <edge id="e32r" from="ring3" to="j18" priority="1" spreadType="center" shape="-13.42,-5.31 -15.31,-6.43 -15.36,-6.59 -15.51,-7.01 -15.66,-7.41 -15.82,-7.81 -16.00,-8.21 -16.18,-8.60 -16.37,-8.99 -16.58,-9.38 -16.79,-9.76 -17.02,-10.13 -17.26,-10.50 -17.52,-10.88 -17.59,-10.99 -17.91,-11.35 -18.22,-11.68 -18.51,-12.00 -18.81,-12.29 -20.32,-13.71 -21.40,-14.74">
        <lane id="e32r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="5.64" width="4.80" shape="-17.02,-10.12 -17.26,-10.50 -17.52,-10.88 -17.59,-10.99 -17.91,-11.35 -18.22,-11.68 -18.51,-12.00 -18.81,-12.29 -20.32,-13.71 -20.86,-14.22"/>
    </edge>
    <edge id="e33r" from="j23" to="j5" priority="1" shape="106.81,-214.86,0.04 107.68,-216.73,0.04">
        <lane id="e33r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="1.91" width="3.80" shape="105.09,-215.66,0.04 105.89,-217.40,0.04"/>
    </edge>
    <edge id="e35" from="ring5" to="j19" priority="1" spreadType="center" shape="-1.87,-15.48 -2.29,-18.35 -1.37,-19.03 -1.05,-19.09 -0.77,-19.15 -0.49,-19.21 -0.21,-19.28 0.08,-19.35 0.36,-19.43 0.64,-19.51 0.92,-19.60 1.20,-19.70 1.49,-19.80 1.77,-19.92 2.05,-20.04 2.33,-20.17 2.61,-20.30 2.88,-20.45 3.15,-20.60 3.42,-20.77 3.69,-20.94 3.96,-21.13 4.22,-21.33 4.54,-21.61 4.87,-21.92 5.20,-22.22 5.53,-22.53 5.86,-22.86 6.03,-23.02 6.45,-23.46 8.92,-21.56 9.14,-21.87 9.42,-22.24 9.68,-22.63 9.97,-23.03 10.24,-23.43 10.51,-23.83 10.76,-24.22 11.02,-24.62 11.27,-25.03 11.53,-25.45 11.77,-25.86 12.01,-26.26 12.26,-26.70 12.43,-27.00">
        <lane id="e35_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.17" width="4.30" shape="2.98,-20.51 3.15,-20.60 3.42,-20.77 3.69,-20.94 3.96,-21.13 4.22,-21.33 4.54,-21.61 4.87,-21.92 5.20,-22.22 5.53,-22.53 5.86,-22.86 6.03,-23.02 6.45,-23.46 8.92,-21.56 9.14,-21.87 9.42,-22.24 9.68,-22.63 9.97,-23.03 10.24,-23.43 10.51,-23.83 10.76,-24.22 11.02,-24.62 11.27,-25.03 11.53,-25.45 11.77,-25.86 12.01,-26.26 12.26,-26.70 12.43,-27.00"/>
    </edge>
    <edge id="e36r" from="j24" to="j20" priority="1" shape="-15.25,-23.20,0.08 -14.76,-23.12,0.08 -14.27,-23.04,0.08 -13.77,-22.98,0.08 -13.27,-22.93,0.08 -12.77,-22.89,0.08 -12.27,-22.87,0.08 -11.77,-22.86,0.08 -11.27,-22.86,0.08 -10.78,-22.88,0.08 -10.28,-22.91,0.08 -9.78,-22.95,0.08 -9.28,-23.01,0.08 -8.82,-23.07,0.08 -4.42,-23.72,0.08">
        <lane id="e36r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.56" width="5.43" shape="-14.81,-25.88,0.08 -14.32,-25.80,0.08 -13.89,-25.73,0.08 -13.47,-25.68,0.08 -13.03,-25.63,0.08 -12.61,-25.60,0.08 -12.19,-25.58,0.08 -11.74,-25.57,0.08 -11.32,-25.57,0.08 -10.92,-25.59,0.08 -10.47,-25.62,0.08 -10.05,-25.65,0.08 -9.62,-25.70,0.08 -9.21,-25.76,0.08 -6.31,-26.18,0.08"/>
    </edge>
    <edge id="e5" from="j3" to="j25" priority="1" shape="-9.71,28.08 -13.79,35.72">
        <lane id="e5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.05" width="4.00" shape="-7.65,28.48 -11.92,36.46"/>
    </edge>
    <edge id="e6r" from="j24" to="j4" priority="1" shape="-19.06,-17.87,0.08 -17.82,-16.80,0.08 -17.43,-16.48,0.08 -17.05,-16.16,0.08 -16.31,-15.58,0.08">
        <lane id="e6r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.00" width="4.17" shape="-17.70,-19.45,0.08 -16.47,-18.39,0.08 -16.10,-18.08,0.08 -15.74,-17.79,0.08 -15.41,-17.52,0.08"/>
    </edge>
    <edge id="e7r" from="j5" to="j23" priority="1" shape="107.68,-216.73,0.04 108.61,-213.99,0.04">
        <lane id="e7r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="3.05" width="3.80" shape="110.00,-215.81,0.04 110.98,-212.92,0.04"/>
    </edge>
    <edge id="e8r" from="ring0" to="j6" priority="1" spreadType="center" shape="18.69,5.73 20.69,6.68 20.77,6.89 20.95,7.30 21.13,7.70 21.33,8.10 21.53,8.49 21.74,8.88 21.95,9.27 22.18,9.65 22.42,10.03 22.66,10.41 22.92,10.78 23.18,11.14 23.47,11.52 23.85,11.91 24.15,12.21 24.47,12.50 24.82,12.82 24.98,12.96 26.39,14.17 27.38,15.01">
        <lane id="e8r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="6.00" width="4.90" shape="22.59,10.30 22.66,10.41 22.92,10.78 23.18,11.14 23.47,11.52 23.85,11.91 24.15,12.21 24.47,12.50 24.82,12.82 24.98,12.96 26.39,14.17 26.81,14.52"/>
    </edge>
    <edge id="e9r" from="j7" to="ring2" priority="1" spreadType="center" shape="-13.85,26.11 -13.72,25.80 -13.53,25.34 -13.34,24.88 -13.16,24.43 -12.99,23.99 -12.81,23.52 -12.63,23.07 -12.46,22.61 -12.28,22.14 -12.13,21.71 -11.97,21.24 -11.80,20.76 -11.64,20.31 -11.49,19.85 -11.66,19.29 -11.54,18.81 -11.43,18.33 -11.33,17.85 -11.22,17.34 -11.14,16.92 -11.09,16.51 -11.05,16.11 -11.02,15.70 -11.01,15.30 -11.02,14.90 -11.04,14.50 -9.80,12.86">
        <lane id="e9r_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.43" width="4.00" shape="-13.85,26.11 -13.72,25.80 -13.53,25.34 -13.34,24.88 -13.16,24.43 -12.99,23.99 -12.81,23.52 -12.63,23.07 -12.46,22.61 -12.28,22.14 -12.13,21.71 -11.97,21.24 -11.80,20.76 -11.64,20.31 -11.49,19.85 -11.66,19.29 -11.54,18.81 -11.43,18.33 -11.40,18.17"/>
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" spreadType="center" shape="18.69,5.73 18.02,7.62 17.13,9.42 16.03,11.10 14.74,12.64 13.28,14.02 11.67,15.21 9.93,16.21 8.09,16.99 6.16,17.56">
        <lane id="ring0_1_0" index="0" speed="8.33" length="0.10" width="4.00" shape="15.67,11.53 15.60,11.61"/>
    </edge>
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" spreadType="center" shape="6.16,17.56 4.02,17.90 1.85,17.98 -0.31,17.77 -2.43,17.29 -4.47,16.55 -6.40,15.55 -8.18,14.31 -9.80,12.86">
        <lane id="ring1_2_0" index="0" speed="8.33" length="3.24" width="4.00" shape="-1.93,17.40 -2.43,17.29 -4.47,16.55 -4.96,16.30"/>
    </edge>
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" spreadType="center" shape="-9.80,12.86 -11.21,11.21 -12.41,9.39 -13.36,7.43 -14.06,5.37 -14.48,3.24 -14.63,1.07 -14.50,-1.10 -14.10,-3.24 -13.42,-5.31">
        <lane id="ring2_3_0" index="0" speed="8.33" length="9.53" width="4.00" shape="-12.62,8.96 -13.36,7.43 -14.06,5.37 -14.48,3.24 -14.63,1.07 -14.55,-0.23"/>
    </edge>
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" spreadType="center" shape="-13.42,-5.31 -12.54,-7.18 -11.44,-8.94 -10.13,-10.54 -8.63,-11.98 -6.97,-13.22">
        <lane id="ring3_4_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-10.85,-9.85 -10.71,-9.99"/>
    </edge>
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" spreadType="center" shape="-6.97,-13.22 -4.51,-14.56 -1.87,-15.48">
        <lane id="ring4_5_0" index="0" speed="8.33" length="0.20" width="4.00" shape="-4.59,-14.53 -4.40,-14.60"/>
    </edge>
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" spreadType="center" shape="-1.87,-15.48 0.27,-15.89 2.45,-16.02 4.63,-15.87 6.77,-15.44 8.84,-14.74 10.80,-13.78 12.62,-12.58 14.27,-11.16">
        <lane id="ring5_6_0" index="0" speed="8.33" length="3.14" width="4.00" shape="6.38,-15.52 6.77,-15.44 8.84,-14.74 9.34,-14.49"/>
    </edge>
    <edge id="ring6_0" from="ring6" to="ring0" priority="3" spreadType="center" shape="14.27,-11.16 15.64,-9.65 16.81,-7.98 17.78,-6.19 18.53,-4.30 19.04,-2.33 19.32,-0.31 19.35,1.72 19.14,3.75 18.69,5.73">
        <lane id="ring6_0_0" index="0" speed="8.33" length="8.16" width="4.00" shape="17.20,-7.27 17.78,-6.19 18.53,-4.30 19.04,-2.33 19.32,-0.31 19.33,0.52"/>
    </edge>

    <junction id="j0" type="priority" x="-161.12" y="290.18" incLanes="e16_0 e2r_0" intLanes=":j0_0_0 :j0_1_0" shape="-158.02,291.81 -164.07,288.29 -164.20,288.52 -158.19,292.10">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j1" type="dead_end" x="-172.07" y="307.80" incLanes="e2_0" intLanes="" shape="-172.07,307.80 -169.11,309.66 -172.07,307.80"/>
    <junction id="j10" type="priority" x="-294.90" y="-327.06" z="0.08" incLanes="e14r_0 e23_0 e23_1" intLanes=":j10_0_0 :j10_1_0 :j10_1_1" shape="-297.51,-324.73,0.08 -289.67,-331.71,0.08 -289.77,-331.83,0.08 -297.61,-324.84,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="j11" type="dead_end" x="-298.64" y="-331.26" z="0.08" incLanes="e23r_0" intLanes="" shape="-298.64,-331.26,0.08 -301.25,-328.93,0.08 -298.64,-331.26,0.08"/>
    <junction id="j12" type="priority" x="21.01" y="-35.91" z="0.04" incLanes="e21r_0" intLanes=":j12_0_0" shape="24.68,-34.31,0.04 21.01,-35.91,0.04 24.68,-34.31,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j13" type="priority" x="58.69" y="55.52" z="0.08" incLanes="e25_0 e12r_0" intLanes=":j13_0_0 :j13_1_0" shape="56.25,59.16,0.08 63.18,54.09,0.08 62.64,53.12,0.08 62.39,52.35,0.08 62.19,51.92,0.08 61.83,51.38,0.08 54.57,56.66,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j14" type="priority" x="157.04" y="192.69" z="0.08" incLanes="e13_0 e25r_0" intLanes=":j14_0_0 :j14_1_0" shape="153.55,194.89,0.08 160.98,190.57,0.08 160.82,190.30,0.08 153.41,194.64,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j15" type="priority" x="25.56" y="19.42" z="0.08" incLanes="e26_0" intLanes=":j15_0_0" shape="23.48,23.26,0.08 26.16,19.89,0.08 23.77,18.04,0.08 20.25,22.58,0.08 21.38,22.98,0.08 22.36,22.86,0.08 22.88,22.93,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j16" type="priority" x="16.51" y="-25.41" z="0.04" incLanes="e24r_0" intLanes=":j16_0_0" shape="20.22,-23.91,0.04 16.54,-25.48,0.04 16.41,-25.18,0.04 20.11,-23.66,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j17" type="priority" x="7.88" y="-27.99" z="0.08" incLanes="e18r_0" intLanes=":j17_0_0" shape="9.24,-28.64,0.08 7.12,-33.12,0.08 6.07,-32.70,0.08 5.69,-32.62,0.08 5.31,-32.54,0.08 4.86,-32.41,0.08 4.27,-32.18,0.08 6.51,-27.36,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j18" type="priority" x="-20.84" y="-17.51" z="0.08" incLanes="e32r_0" intLanes=":j18_0_0" shape="-22.51,-12.49,0.08 -19.20,-15.96,0.08 -21.39,-18.03,0.08 -24.27,-14.98,0.08 -23.56,-14.10,0.08 -23.21,-13.37,0.08 -22.95,-12.96,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j19" type="priority" x="14.37" y="-26.06" z="0.04" incLanes="e35_0" intLanes=":j19_0_0" shape="14.41,-26.14,0.04 10.64,-28.20,0.04 10.51,-27.98,0.04 14.26,-25.86,0.04">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="37.97" y="29.13" z="0.08" incLanes="e3_0" intLanes=":j2_0_0" shape="38.07,29.24,0.08 41.46,26.29,0.08 41.26,26.06,0.08 37.87,29.02,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j20" type="priority" x="-4.42" y="-23.72" z="0.08" incLanes="e36r_0" intLanes=":j20_0_0" shape="-2.93,-23.98,0.08 -3.78,-29.23,0.08 -6.71,-28.87,0.08 -5.92,-23.50,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j21" type="priority" x="-46.26" y="-47.24" z="0.08" incLanes="e17_0 e0r_0 e0r_1" intLanes=":j21_0_0 :j21_1_0 :j21_1_1" shape="-48.33,-43.04,0.08 -39.41,-49.80,0.08 -42.04,-53.25,0.08 -50.34,-46.82,0.08 -49.52,-45.47,0.08 -49.33,-44.93,0.08 -49.13,-44.40,0.08 -48.84,-43.80,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="j22" type="priority" x="47.06" y="40.66" z="0.08" incLanes="e12_0 e1r_0" intLanes=":j22_0_0 :j22_1_0" shape="45.29,44.80,0.08 52.27,39.16,0.08 51.18,38.01,0.08 50.30,37.30,0.08 49.81,36.84,0.08 49.21,36.14,0.08 42.43,41.79,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j23" type="priority" x="72.13" y="-141.14" z="0.04" incLanes="e7r_0 e15r_0" intLanes=":j23_0_0 :j23_1_0" shape="112.07,-212.41,0.04 103.36,-216.46,0.04 32.09,-69.22,0.04 39.23,-65.60,0.04">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j24" type="priority" x="-25.46" y="-26.86" z="0.08" incLanes="e10r_0 e10r_1" intLanes=":j24_0_0 :j24_1_0" shape="-19.06,-17.87,0.08 -16.34,-21.03,0.08 -15.25,-23.20,0.08 -14.38,-28.56,0.08 -18.32,-29.29,0.08 -21.24,-30.13,0.08 -23.51,-31.24,0.08 -25.52,-32.83,0.08 -27.65,-35.06,0.08 -30.27,-38.12,0.08 -35.62,-33.61,0.08 -32.44,-29.93,0.08 -29.97,-27.31,0.08 -27.82,-25.26,0.08 -25.56,-23.33,0.08 -22.78,-21.02,0.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j25" type="priority" x="-21.37" y="49.10" incLanes="e5_0 e16r_0" intLanes=":j25_0_0 :j25_1_0" shape="-10.08,37.26 -19.10,33.34 -21.66,39.43 -23.48,43.97 -24.97,47.72 -26.60,51.40 -28.79,55.76 -32.00,61.53 -25.92,65.01">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="j26" type="priority" x="18.64" y="-38.77" z="0.06" incLanes="e30r_0 e28r_0" intLanes=":j26_0_0 :j26_1_0" shape="27.47,-50.64,0.06 23.86,-52.36,0.06 21.56,-47.41,0.06 19.72,-43.66,0.06 17.87,-40.73,0.06 15.54,-38.28,0.06 12.25,-35.93,0.06 7.54,-33.33,0.06 9.79,-28.91,0.06 10.66,-29.25,0.06 10.89,-29.24,0.06 10.99,-29.10,0.06 10.96,-28.84,0.06 10.78,-28.47,0.06 14.56,-26.41,0.06">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="j3" type="priority" x="-9.71" y="28.08" incLanes="e22_0" intLanes=":j3_0_0" shape="-5.45,28.66 -8.95,26.72 -9.42,27.53 -5.89,29.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j4" type="priority" x="-16.31" y="-15.58" z="0.08" incLanes="e6r_0" intLanes=":j4_0_0" shape="-14.43,-14.27,0.08 -11.84,-18.16,0.08 -12.71,-18.47,0.08 -13.02,-18.55,0.08 -13.33,-18.66,0.08 -13.67,-18.83,0.08 -14.13,-19.17,0.08 -16.68,-15.87,0.08 -15.86,-15.22,0.08 -15.58,-15.01,0.08 -15.28,-14.82,0.08 -14.92,-14.58,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j5" type="dead_end" x="107.68" y="-216.73" z="0.04" incLanes="e33r_0" intLanes="" shape="107.74,-216.86,0.04 104.30,-218.47,0.04 104.17,-218.20,0.04 107.62,-216.60,0.04"/>
    <junction id="j6" type="priority" x="26.92" y="17.85" z="0.08" incLanes="e8r_0" intLanes=":j6_0_0" shape="27.49,18.34,0.08 30.42,14.92,0.08 29.64,14.11,0.08 29.18,13.46,0.08 28.87,13.10,0.08 28.39,12.66,0.08 25.22,16.39,0.08">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j7" type="priority" x="-12.06" y="27.02" incLanes="e27r_0" intLanes=":j7_0_0" shape="-11.98,26.81 -15.66,25.26 -15.78,25.54 -12.09,27.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="j8" type="dead_end" x="163.10" y="203.10" z="0.08" incLanes="e13r_0" intLanes="" shape="163.10,203.10,0.08 166.96,200.85,0.08 163.10,203.10,0.08"/>
    <junction id="j9" type="priority" x="-69.36" y="-72.68" z="0.08" incLanes="e0_0 e14_0 e14_1" intLanes=":j9_0_0 :j9_1_0 :j9_1_1" shape="-71.97,-70.34,0.08 -63.85,-77.00,0.08 -64.02,-77.21,0.08 -72.18,-70.60,0.08">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ring0" type="priority" x="18.69" y="5.73" incLanes="ring6_0_0" intLanes=":ring0_0_0 :ring0_1_0" shape="20.97,12.26 24.23,8.31 22.58,5.84 22.03,4.90 21.65,3.91 21.43,2.67 21.34,0.97 17.33,0.08 17.34,2.53 17.22,4.41 16.90,5.93 16.26,7.35 15.21,8.89 13.68,10.80 17.66,12.27 18.80,11.33 19.36,11.20 19.90,11.30 20.42,11.63">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring1" type="priority" x="6.16" y="17.56" incLanes="e19_0 ring0_1_0" intLanes=":ring1_0_0 :ring1_1_0 :ring1_2_0" shape="-2.08,22.61 1.87,24.57 4.97,23.23 6.18,23.06 7.42,22.97 8.91,22.79 10.81,22.33 15.06,15.12 14.93,15.20 15.23,14.93 15.64,14.54 16.08,14.11 16.47,13.69 14.84,9.27 12.58,12.17 10.08,14.30 7.36,15.67 4.40,16.29 1.20,16.14 -2.22,15.24 -1.64,19.52">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="ring2" type="priority" x="-9.80" y="12.86" incLanes="ring1_2_0 e9r_0" intLanes=":ring2_0_0 :ring2_1_0" shape="-6.32,17.84 -3.58,14.74 -5.73,13.90 -7.22,13.13 -8.32,12.24 -9.21,11.12 -10.05,9.63 -11.04,7.63 -14.19,10.30 -13.09,12.73 -12.86,13.62 -12.81,14.54 -12.93,15.63 -13.21,17.06 -9.51,19.32 -9.23,17.73 -8.79,17.34 -8.16,17.24 -7.34,17.40">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="ring3" type="priority" x="-13.42" y="-5.31" incLanes="ring2_3_0" intLanes=":ring3_0_0 :ring3_1_0" shape="-8.04,-9.77 -11.84,-11.61 -13.01,-10.67 -13.59,-10.58 -14.15,-10.74 -14.71,-11.16 -15.28,-11.85 -18.77,-8.38 -17.29,-5.77 -16.85,-4.80 -16.58,-3.79 -16.47,-2.54 -16.52,-0.86 -12.59,0.41 -12.41,-2.01 -12.15,-3.85 -11.70,-5.32 -10.93,-6.66 -9.75,-8.07">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring4" type="priority" x="-6.97" y="-13.22" incLanes="e11r_0 ring3_4_0" intLanes=":ring4_0_0 :ring4_1_0" shape="-1.35,-13.54 -3.29,-17.10 -5.85,-16.51 -6.80,-16.57 -7.75,-16.80 -8.88,-17.17 -10.30,-17.62 -13.58,-13.90 -12.29,-12.97 -12.04,-12.45 -12.02,-11.87 -12.24,-11.24 -12.69,-10.57 -10.15,-7.23 -8.86,-9.17 -7.73,-10.51 -6.59,-11.44 -5.27,-12.14 -3.58,-12.78">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="ring5" type="priority" x="-1.87" y="-15.48" incLanes="ring4_5_0" intLanes=":ring5_0_0 :ring5_1_0" shape="6.75,-13.34 6.03,-17.63 4.98,-18.06 4.79,-18.37 4.83,-18.74 5.10,-19.17 5.59,-19.68 -0.18,-21.51 -3.12,-19.84 -3.87,-18.79 -4.58,-17.66 -5.59,-16.50 -7.21,-15.37 -5.87,-11.54 -3.61,-12.63 -1.42,-13.40 0.72,-13.86 2.79,-14.00 4.80,-13.83">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring6" type="priority" x="14.27" y="-11.16" incLanes="e29r_0 ring5_6_0" intLanes=":ring6_0_0 :ring6_1_0" shape="15.67,-5.89 18.73,-8.64 17.52,-11.09 17.27,-12.04 17.22,-13.02 17.37,-14.18 17.68,-15.61 13.90,-17.63 13.67,-16.00 13.24,-15.60 12.60,-15.48 11.74,-15.63 10.68,-16.07 8.00,-12.91 10.17,-12.11 11.67,-11.35 12.78,-10.47 13.69,-9.35 14.59,-7.87">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>

    <connection from="e0" to="e14r" fromLane="0" toLane="0" via=":j9_0_0" dir="s" state="M"/>
    <connection from="e0r" to="e10r" fromLane="0" toLane="0" shape="-43.42,-52.18 -43.08,-51.74 -42.76,-51.33 -42.44,-50.91 -42.13,-50.50 -42.06,-50.41 -40.80,-48.74" via=":j21_1_0" dir="s" state="M"/>
    <connection from="e0r" to="e10r" fromLane="1" toLane="1" shape="-46.19,-50.03 -45.84,-49.60 -45.53,-49.19 -45.22,-48.79 -44.92,-48.39 -44.85,-48.30 -43.59,-46.63" via=":j21_1_1" dir="s" state="M"/>
    <connection from="e10r" to="e36r" fromLane="0" toLane="0" shape="-31.61,-37.00 -30.95,-36.21 -30.58,-35.77 -30.26,-35.39 -29.44,-34.44 -29.12,-34.08 -28.80,-33.74 -28.47,-33.40 -28.13,-33.06 -27.78,-32.74 -27.43,-32.42 -27.08,-32.10 -26.72,-31.80 -26.35,-31.50 -25.98,-31.20 -25.61,-30.92 -25.23,-30.64 -24.84,-30.36 -24.45,-30.09 -24.06,-29.83 -23.67,-29.58 -23.27,-29.33 -22.86,-29.09 -22.46,-28.85 -22.05,-28.62 -21.86,-28.51 -21.65,-28.40 -21.23,-28.17 -20.82,-27.96 -20.40,-27.75 -19.98,-27.54 -19.73,-27.42 -19.32,-27.24 -18.92,-27.06 -18.52,-26.90 -18.11,-26.75 -17.70,-26.60 -17.29,-26.46 -16.88,-26.34 -16.46,-26.22 -16.05,-26.11 -15.63,-26.01 -15.21,-25.92 -14.81,-25.88" via=":j24_0_0" dir="R" state="M"/>
    <connection from="e10r" to="e6r" fromLane="1" toLane="0" shape="-34.28,-34.74 -33.64,-33.97 -32.93,-33.13 -32.61,-32.76 -32.29,-32.39 -31.97,-32.03 -31.64,-31.67 -31.31,-31.31 -30.98,-30.96 -30.64,-30.61 -30.30,-30.27 -29.95,-29.93 -29.61,-29.59 -29.23,-29.22 -28.87,-28.89 -28.52,-28.55 -28.16,-28.22 -27.80,-27.89 -27.44,-27.57 -27.08,-27.24 -26.71,-26.92 -26.35,-26.60 -25.98,-26.28 -25.71,-26.06 -24.12,-24.69 -21.17,-22.23 -20.63,-21.79 -19.85,-21.16 -17.70,-19.45" via=":j24_1_0" dir="s" state="M"/>
    <connection from="e11r" to="ring4_5" fromLane="0" toLane="0" via=":ring4_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e12" to="e26" fromLane="0" toLane="0" shape="46.84,43.55 45.52,41.92 45.46,41.85 44.83,41.08 44.08,40.42" via=":j22_0_0" dir="s" state="M"/>
    <connection from="e12r" to="e25r" fromLane="0" toLane="0" via=":j13_1_0" dir="s" state="M"/>
    <connection from="e13" to="e25" fromLane="0" toLane="0" via=":j14_0_0" dir="s" state="M"/>
    <connection from="e14" to="e0r" fromLane="0" toLane="0" via=":j9_1_0" dir="s" state="M"/>
    <connection from="e14" to="e0r" fromLane="1" toLane="1" via=":j9_1_1" dir="s" state="M"/>
    <connection from="e14r" to="e23r" fromLane="0" toLane="0" via=":j10_0_0" dir="s" state="M"/>
    <connection from="e15r" to="e33r" fromLane="0" toLane="0" shape="33.88,-68.31 34.89,-70.14 35.83,-72.02 52.17,-104.87 52.83,-106.20 53.49,-107.55 53.92,-108.44 54.36,-109.34 87.51,-178.09 88.15,-179.44 89.01,-181.24 89.65,-182.59 105.09,-215.66" via=":j23_1_0" dir="s" state="M"/>
    <connection from="e16" to="e2" fromLane="0" toLane="0" via=":j0_0_0" dir="s" state="M"/>
    <connection from="e16r" to="e27r" fromLane="0" toLane="0" shape="-30.48,62.40 -30.46,61.86 -29.98,61.00 -29.69,60.48 -28.68,58.64 -26.59,54.83 -26.35,54.40 -26.13,53.97 -25.90,53.54 -25.68,53.11 -25.46,52.68 -25.24,52.24 -25.02,51.81 -24.81,51.37 -24.61,50.93 -24.40,50.49 -24.20,50.05 -24.00,49.61 -23.81,49.16 -23.61,48.72 -23.42,48.27 -23.24,47.82 -23.06,47.37 -22.88,46.92 -22.47,45.89 -22.28,45.41 -22.09,44.94 -21.90,44.47 -21.71,44.00 -21.51,43.53 -21.32,43.06 -21.12,42.59 -20.91,42.13 -20.71,41.66 -20.51,41.19 -20.30,40.73 -20.09,40.27 -19.88,39.80 -19.66,39.34 -19.45,38.88 -18.86,37.63 -18.44,36.73 -18.03,35.83 -17.62,34.93 -17.26,34.13" via=":j25_1_0" dir="s" state="M"/>
    <connection from="e17" to="e0" fromLane="0" toLane="0" shape="-46.66,-44.31 -47.93,-45.99 -47.98,-46.06 -48.28,-46.45 -48.58,-46.84 -48.88,-47.23 -48.95,-47.89" via=":j21_0_0" dir="s" state="M"/>
    <connection from="e18r" to="e30r" fromLane="0" toLane="0" via=":j17_0_0" dir="s" state="M"/>
    <connection from="e19" to="ring1_2" fromLane="0" toLane="0" via=":ring1_0_0" dir="R" state="m" visibility="9.00"/>
    <connection from="e1r" to="e12r" fromLane="0" toLane="0" shape="47.52,37.63 48.33,38.24 48.63,38.62 49.01,39.08 50.34,40.73" via=":j22_1_0" dir="s" state="M"/>
    <connection from="e21r" to="e24r" fromLane="0" toLane="0" via=":j12_0_0" dir="s" state="M"/>
    <connection from="e22" to="e5" fromLane="0" toLane="0" via=":j3_0_0" dir="s" state="M"/>
    <connection from="e23" to="e14" fromLane="0" toLane="0" via=":j10_1_0" dir="s" state="M"/>
    <connection from="e23" to="e14" fromLane="1" toLane="1" via=":j10_1_1" dir="s" state="M"/>
    <connection from="e24r" to="e29r" fromLane="0" toLane="0" via=":j16_0_0" dir="s" state="M"/>
    <connection from="e25" to="e12" fromLane="0" toLane="0" via=":j13_0_0" dir="s" state="M"/>
    <connection from="e25r" to="e13r" fromLane="0" toLane="0" via=":j14_1_0" dir="s" state="M"/>
    <connection from="e26" to="e19" fromLane="0" toLane="0" via=":j15_0_0" dir="s" state="M"/>
    <connection from="e27r" to="e9r" fromLane="0" toLane="0" via=":j7_0_0" dir="s" state="M"/>
    <connection from="e28r" to="e15r" fromLane="0" toLane="0" shape="12.67,-27.44 12.97,-27.98 16.93,-35.10 17.67,-36.42 18.59,-38.04 19.09,-38.91 19.52,-39.65 20.02,-40.52 20.90,-42.03 21.14,-42.45 21.38,-42.87 21.61,-43.29 21.84,-43.71 22.06,-44.14 22.29,-44.57 22.50,-45.00 22.71,-45.42 24.75,-49.61 25.66,-51.50" via=":j26_1_0" dir="s" state="m"/>
    <connection from="e29r" to="ring6_0" fromLane="0" toLane="0" via=":ring6_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="e2r" to="e16r" fromLane="0" toLane="0" via=":j0_1_0" dir="s" state="M"/>
    <connection from="e3" to="e1r" fromLane="0" toLane="0" via=":j2_0_0" dir="s" state="M"/>
    <connection from="e30r" to="e15r" fromLane="0" toLane="0" shape="8.67,-31.12 9.11,-31.35 9.52,-31.56 9.92,-31.79 10.32,-32.01 10.71,-32.25 11.11,-32.49 11.49,-32.74 11.88,-32.99 12.26,-33.25 12.64,-33.51 13.01,-33.78 13.38,-34.06 13.75,-34.34 14.11,-34.63 14.46,-34.92 14.82,-35.22 15.16,-35.53 15.51,-35.84 15.85,-36.15 16.18,-36.48 16.35,-36.64 16.69,-36.98 17.02,-37.32 17.34,-37.66 17.66,-38.01 17.97,-38.36 18.28,-38.71 18.58,-39.07 18.88,-39.43 19.17,-39.80 19.46,-40.17 19.74,-40.55 20.02,-40.93 20.29,-41.31 20.55,-41.70 20.81,-42.09 21.07,-42.49 21.32,-42.89 21.56,-43.29 21.80,-43.70 22.03,-44.11 22.25,-44.52 22.48,-44.94 22.60,-45.19 24.39,-49.78 25.66,-51.50" via=":j26_0_0" dir="s" state="M"/>
    <connection from="e32r" to="e17" fromLane="0" toLane="0" via=":j18_0_0" dir="s" state="M"/>
    <connection from="e35" to="e28r" fromLane="0" toLane="0" via=":j19_0_0" dir="s" state="M"/>
    <connection from="e36r" to="e18r" fromLane="0" toLane="0" via=":j20_0_0" dir="s" state="M"/>
    <connection from="e5" to="e16" fromLane="0" toLane="0" shape="-11.92,36.46 -14.90,42.05 -15.85,43.82 -16.57,45.14 -17.53,46.90 -18.26,48.22 -19.24,49.98 -25.17,60.58 -25.47,61.10 -25.95,61.97 -26.19,62.41 -26.48,62.94 -26.97,63.82 -27.44,64.14" via=":j25_0_0" dir="s" state="M"/>
    <connection from="e6r" to="e11r" fromLane="0" toLane="0" via=":j4_0_0" dir="s" state="M"/>
    <connection from="e7r" to="e21r" fromLane="0" toLane="0" shape="110.98,-212.92 110.34,-213.14 39.32,-70.28 38.38,-68.40 37.44,-66.51" via=":j23_0_0" dir="l" state="M"/>
    <connection from="e8r" to="e3" fromLane="0" toLane="0" via=":j6_0_0" dir="s" state="M"/>
    <connection from="e9r" to="ring2_3" fromLane="0" toLane="0" via=":ring2_1_0" dir="r" state="m" visibility="9.00"/>
    <connection from="ring0_1" to="e22" fromLane="0" toLane="0" via=":ring1_1_0" dir="r" state="M"/>
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" via=":ring1_2_0" dir="s" state="M"/>
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" via=":ring2_0_0" dir="s" state="M"/>
    <connection from="ring2_3" to="e32r" fromLane="0" toLane="0" via=":ring3_0_0" dir="r" state="M"/>
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" via=":ring3_1_0" dir="s" state="M"/>
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" via=":ring4_1_0" dir="s" state="M"/>
    <connection from="ring4_5" to="e35" fromLane="0" toLane="0" via=":ring5_0_0" dir="r" state="M"/>
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" via=":ring5_1_0" dir="s" state="M"/>
    <connection from="ring5_6" to="ring6_0" fromLane="0" toLane="0" via=":ring6_1_0" dir="s" state="M"/>
    <connection from="ring6_0" to="e8r" fromLane="0" toLane="0" via=":ring0_0_0" dir="r" state="M"/>
    <connection from="ring6_0" to="ring0_1" fromLane="0" toLane="0" via=":ring0_1_0" dir="s" state="M"/>

    <connection from=":j0_0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j0_1" to="e16r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_0" to="e23r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_1" to="e14" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j12_0" to="e24r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_0" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_1" to="e25r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_0" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j14_1" to="e13r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j15_0" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j16_0" to="e29r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j17_0" to="e30r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j18_0" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j19_0" to="e28r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_0" to="e1r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_0" to="e18r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_0" to="e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_1" to="e10r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_1" to="e10r" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":j22_0" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_1" to="e12r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_0" to="e21r" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":j23_1" to="e33r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j24_0" to="e36r" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":j24_1" to="e6r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j25_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j25_1" to="e27r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j26_0" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j26_1" to="e15r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j3_0" to="e5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j4_0" to="e11r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j6_0" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j7_0" to="e9r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_0" to="e14r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_1" to="e0r" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j9_1" to="e0r" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring0_0" to="e8r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring0_1" to="ring0_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring1_0" to="ring1_2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":ring1_1" to="e22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring1_2" to="ring1_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_0" to="ring2_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring2_1" to="ring2_3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_0" to="e32r" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring3_1" to="ring3_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring4_0" to="ring4_5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring4_1" to="ring4_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring5_0" to="e35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring5_1" to="ring5_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring6_0" to="ring6_0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":ring6_1" to="ring6_0" fromLane="0" toLane="0" dir="s" state="M"/>

    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_0"/>

</net>
