<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb2: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-298.64,-331.26,163.10,307.80" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.38910106975534 +lon_0=10.73518457232725 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <edge id="e0r" from="j9" to="j20" priority="1" numLanes="2" speed="13.89" shape="-69.36,-72.68,0.08 -69.04,-72.29,0.08 -68.41,-71.52,0.08 -67.77,-70.75,0.08 -67.12,-69.99,0.08 -66.80,-69.61,0.08 -66.14,-68.86,0.08 -65.81,-68.48,0.08 -65.15,-67.73,0.08 -64.48,-66.99,0.08 -63.80,-66.25,0.08 -63.12,-65.52,0.08 -62.78,-65.16,0.08 -62.09,-64.43,0.08 -61.39,-63.71,0.08 -60.69,-63.00,0.08 -59.99,-62.29,0.08 -59.63,-61.94,0.08 -58.92,-61.24,0.08 -58.20,-60.54,0.08 -57.31,-59.69,0.08 -56.95,-59.35,0.08 -56.59,-59.00,0.08 -56.23,-58.65,0.08 -55.88,-58.30,0.08 -55.52,-57.94,0.08 -55.17,-57.59,0.08 -54.82,-57.23,0.08 -54.47,-56.87,0.08 -54.12,-56.51,0.08 -53.78,-56.15,0.08 -53.44,-55.79,0.08 -53.10,-55.42,0.08 -52.76,-55.05,0.08 -52.42,-54.68,0.08 -52.08,-54.31,0.08 -51.75,-53.94,0.08 -51.42,-53.57,0.08 -51.08,-53.19,0.08 -50.76,-52.82,0.08 -50.43,-52.44,0.08 -50.10,-52.06,0.08 -49.78,-51.68,0.08 -49.46,-51.29,0.08 -49.14,-50.91,0.08 -48.82,-50.52,0.08 -48.51,-50.14,0.08 -48.19,-49.75,0.08 -47.88,-49.36,0.08 -47.57,-48.96,0.08" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e1r" from="j2" to="j21" priority="1" numLanes="1" speed="13.89" shape="37.97,29.13,0.08 38.30,29.51,0.08 38.62,29.89,0.08 38.95,30.27,0.08 39.27,30.65,0.08 39.59,31.04,0.08 39.90,31.43,0.08 40.22,31.81,0.08 40.53,32.21,0.08 40.84,32.60,0.08 41.14,32.99,0.08 41.45,33.39,0.08 41.75,33.79,0.08 43.47,36.07,0.08 44.07,36.87,0.08 44.38,37.26,0.08 44.99,38.05,0.08 45.30,38.45,0.08 45.75,39.02,0.08" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e10r" from="j20" to="j23" priority="1" numLanes="2" speed="13.89" shape="-44.99,-45.57,0.08 -43.96,-44.21,0.08 -43.05,-43.02,0.08 -42.44,-42.23,0.08 -40.22,-39.33,0.08 -39.60,-38.54,0.08 -38.99,-37.76,0.08 -38.37,-36.97,0.08 -38.05,-36.58,0.08 -37.43,-35.80,0.08 -37.11,-35.41,0.08 -36.48,-34.64,0.08 -36.16,-34.25,0.08 -35.62,-33.61,0.08" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e11r" from="j4" to="ring5" priority="1" numLanes="1" speed="13.89" shape="-13.83,-16.62 -13.39,-16.40 -12.94,-16.20 -12.49,-16.01 -12.03,-15.83 -11.56,-15.67 -11.10,-15.51 -10.64,-15.34 -10.19,-15.17 -9.75,-14.98 -9.32,-14.78 -8.90,-14.57 -8.49,-14.34 -8.10,-14.09 -7.71,-13.82 -7.33,-13.53 -6.97,-13.22" width="4.60" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e12r" from="j21" to="j13" priority="1" numLanes="1" speed="13.89" shape="48.40,42.29,0.08 49.03,43.07,0.08 49.97,44.23,0.08 50.59,45.01,0.08 51.84,46.58,0.08 53.22,48.32,0.08 53.53,48.72,0.08 54.15,49.50,0.08 54.76,50.29,0.08 55.37,51.09,0.08 55.68,51.48,0.08 56.28,52.28,0.08 56.88,53.08,0.08 57.18,53.48,0.08 57.78,54.28,0.08 58.08,54.68,0.08 58.69,55.52,0.08" width="4.98" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13r" from="j14" to="j8" priority="1" numLanes="1" speed="13.89" width="4.47" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e14r" from="j9" to="j10" priority="1" numLanes="1" speed="13.89" shape="-69.36,-72.68,0.08 -70.51,-74.10,0.08 -71.14,-74.87,0.08 -71.77,-75.65,0.08 -72.41,-76.42,0.08 -73.36,-77.58,0.08 -74.64,-79.11,0.08 -75.61,-80.26,0.08 -76.25,-81.03,0.08 -77.79,-82.85,0.08 -78.44,-83.61,0.08 -79.09,-84.37,0.08 -80.07,-85.50,0.08 -81.05,-86.64,0.08 -81.71,-87.39,0.08 -82.69,-88.52,0.08 -83.35,-89.27,0.08 -84.68,-90.77,0.08 -294.90,-327.06,0.08" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e15r" from="j25" to="j22" priority="1" numLanes="1" speed="13.89" shape="27.47,-50.64,0.04 29.53,-54.97,0.04 30.18,-56.32,0.04 30.83,-57.67,0.04 31.27,-58.57,0.04 31.71,-59.47,0.04 32.59,-61.26,0.04 33.04,-62.16,0.04 35.66,-67.41,0.04" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e16r" from="j0" to="j24" priority="1" numLanes="1" speed="13.89" shape="-161.12,290.18 -39.34,80.51 -38.84,79.64 -38.33,78.78 -37.82,77.92 -37.05,76.64 -36.53,75.78 -36.01,74.92 -35.49,74.07 -34.97,73.22 -34.18,71.94 -33.02,70.10 -32.76,69.68 -32.23,68.82 -31.97,68.40 -31.45,67.54 -31.19,67.11 -30.68,66.25 -30.18,65.39 -29.68,64.53 -29.43,64.09 -28.96,63.27" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e18r" from="j19" to="j25" priority="1" numLanes="1" speed="13.89" shape="-4.42,-23.72 -3.93,-23.80 -3.43,-23.88 -2.94,-23.98 -2.45,-24.08 -1.97,-24.20 -1.48,-24.32 -1.00,-24.45 -0.52,-24.59 -0.04,-24.74 0.43,-24.89 0.91,-25.06 1.38,-25.23 2.27,-25.58 2.73,-25.76 3.19,-25.95 3.66,-26.13 4.12,-26.33 4.58,-26.52 5.04,-26.72 5.50,-26.91 5.96,-27.12 6.41,-27.32 6.87,-27.52 7.32,-27.73 7.88,-27.99 8.81,-28.43 9.27,-28.65 9.71,-28.87 9.84,-28.94" width="5.31" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e2r" from="j1" to="j0" priority="1" numLanes="1" speed="13.89" shape="-172.07,307.80 -163.86,294.72 -163.59,294.30 -163.07,293.45 -162.81,293.02 -162.29,292.16 -162.03,291.74 -161.53,290.87 -161.12,290.18" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j22" to="j12" priority="1" numLanes="1" speed="13.89" shape="35.66,-67.41,0.04 34.90,-65.91,0.04 34.24,-64.56,0.04 33.80,-63.67,0.04 32.92,-61.87,0.04 32.49,-60.97,0.04 31.62,-59.16,0.04 31.19,-58.26,0.04 30.55,-56.91,0.04 29.70,-55.10,0.04 29.28,-54.19,0.04 28.44,-52.37,0.04 28.02,-51.46,0.04 27.61,-50.55,0.04 23.76,-42.08,0.04 23.34,-41.17,0.04 22.53,-39.34,0.04 22.12,-38.43,0.04 21.51,-37.06,0.04 21.01,-35.91,0.04" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e23r" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e24r" from="j12" to="j16" priority="1" numLanes="1" speed="13.89" shape="21.01,-35.90,0.04 20.61,-34.98,0.04 20.21,-34.06,0.04 19.56,-32.56,0.04 16.51,-25.41,0.04" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e25r" from="j13" to="j14" priority="1" numLanes="1" speed="13.89" shape="58.69,55.52,0.08 94.29,104.14,0.08 95.18,105.34,0.08 95.78,106.15,0.08 96.97,107.75,0.08 97.87,108.95,0.08 98.47,109.75,0.08 99.38,110.95,0.08 99.99,111.74,0.08 100.59,112.54,0.08 101.81,114.12,0.08 102.73,115.31,0.08 119.18,136.44,0.08 120.40,138.02,0.08 121.32,139.21,0.08 121.92,140.01,0.08 122.53,140.81,0.08 123.43,142.00,0.08 124.04,142.80,0.08 124.64,143.60,0.08 125.53,144.80,0.08 126.42,146.01,0.08 127.02,146.81,0.08 127.91,148.02,0.08 128.79,149.23,0.08 129.38,150.04,0.08 129.96,150.86,0.08 130.54,151.67,0.08 131.71,153.29,0.08 132.57,154.52,0.08 133.15,155.34,0.08 134.01,156.56,0.08 134.87,157.79,0.08 135.44,158.62,0.08 136.01,159.44,0.08 136.57,160.26,0.08 137.42,161.50,0.08 137.98,162.33,0.08 138.54,163.16,0.08 139.10,163.99,0.08 140.22,165.65,0.08 140.77,166.48,0.08 141.32,167.31,0.08 141.87,168.15,0.08 142.42,168.98,0.08 142.97,169.82,0.08 143.79,171.08,0.08 144.33,171.92,0.08 145.41,173.60,0.08 146.22,174.86,0.08 146.75,175.71,0.08 147.82,177.40,0.08 148.35,178.25,0.08 148.88,179.10,0.08 149.41,179.95,0.08 149.93,180.80,0.08 150.46,181.65,0.08 151.50,183.36,0.08 152.28,184.64,0.08 153.31,186.35,0.08 154.07,187.64,0.08 154.58,188.50,0.08 155.09,189.36,0.08 155.85,190.66,0.08 157.04,192.69,0.08" width="4.47" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e27r" from="j24" to="j7" priority="1" numLanes="1" speed="13.89" shape="-15.43,34.93 -15.03,34.01 -14.63,33.10 -14.24,32.18 -12.06,27.02" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e28r" from="j18" to="j25" priority="1" numLanes="1" speed="13.89" shape="14.37,-26.06,0.04 14.85,-26.94,0.04" width="4.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e29r" from="j16" to="ring7" priority="1" numLanes="1" speed="13.89" shape="18.29,-24.49 18.10,-24.03 17.92,-23.57 17.74,-23.11 17.55,-22.66 17.37,-22.20 17.20,-21.74 17.02,-21.28 16.85,-20.82 16.71,-20.36 16.58,-19.90 16.46,-19.43 16.34,-18.97 16.22,-18.50 16.11,-18.03 16.02,-17.56 15.93,-17.08 15.85,-16.61 15.79,-16.13 15.74,-15.65 15.68,-15.17 15.60,-14.70 15.49,-14.24 15.36,-13.78 15.22,-13.33 15.06,-12.88 14.89,-12.44 14.70,-12.01 14.50,-11.58 14.27,-11.16" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e32r" from="ring4" to="j17" priority="1" numLanes="1" speed="13.89" shape="-13.42,-5.31 -13.79,-5.60 -14.15,-5.91 -14.48,-6.23 -14.80,-6.56 -15.11,-6.91 -15.40,-7.28 -15.68,-7.65 -15.94,-8.04 -16.19,-8.43 -16.44,-8.84 -16.68,-9.26 -16.92,-9.67 -17.18,-10.08 -17.45,-10.48 -17.73,-10.87 -18.03,-11.25 -18.33,-11.62 -18.65,-11.98 -18.97,-12.34 -19.30,-12.69 -19.64,-13.04 -19.99,-13.38 -20.34,-13.72 -20.69,-14.06 -21.05,-14.40 -21.40,-14.74" width="4.80" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e33r" from="j22" to="j5" priority="1" numLanes="1" speed="13.89" shape="106.81,-214.86,0.04 107.68,-216.73,0.04" width="3.80" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e36r" from="j23" to="j19" priority="1" numLanes="1" speed="13.89" shape="-15.25,-23.20,0.08 -14.76,-23.12,0.08 -14.27,-23.04,0.08 -13.77,-22.98,0.08 -13.27,-22.93,0.08 -12.77,-22.89,0.08 -12.27,-22.87,0.08 -11.77,-22.86,0.08 -11.27,-22.86,0.08 -10.78,-22.88,0.08 -10.28,-22.91,0.08 -9.78,-22.95,0.08 -9.28,-23.01,0.08 -8.82,-23.07,0.08 -4.42,-23.72,0.08" width="5.43" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e6r" from="j23" to="j4" priority="1" numLanes="1" speed="13.89" shape="-19.06,-17.87,0.08 -17.82,-16.80,0.08 -17.43,-16.48,0.08 -17.05,-16.16,0.08 -16.66,-15.85,0.08 -16.31,-15.58,0.08" width="4.17" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e7r" from="j5" to="j22" priority="1" numLanes="1" speed="13.89" shape="107.68,-216.73,0.04 124.34,-252.41,0.04 124.62,-252.82,0.04 125.02,-253.12,0.04 125.49,-253.27,0.04 125.99,-253.26,0.04 126.37,-253.13,0.04 126.78,-252.84,0.04 127.07,-252.44,0.04 127.21,-251.96,0.04 127.20,-251.47,0.04 127.07,-251.08,0.04 108.61,-213.99,0.04" width="3.80" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="ring0" to="j6" priority="1" numLanes="1" speed="13.89" shape="18.69,5.73 19.09,5.98 19.46,6.26 19.82,6.54 20.16,6.85 20.49,7.17 20.80,7.50 21.10,7.86 21.38,8.22 21.65,8.60 21.91,8.99 22.17,9.40 22.42,9.80 22.69,10.20 22.96,10.59 23.25,10.97 23.55,11.34 23.86,11.71 24.18,12.06 24.51,12.41 24.85,12.75 25.20,13.08 25.55,13.41 25.91,13.73 26.27,14.05 26.64,14.37 27.01,14.69 27.38,15.01" width="4.90" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e9r" from="j7" to="ring3" priority="1" numLanes="1" speed="13.89" shape="-13.85,26.11 -13.67,25.65 -13.48,25.20 -13.30,24.74 -13.13,24.28 -12.95,23.83 -12.78,23.37 -12.61,22.91 -12.45,22.45 -12.31,21.99 -12.18,21.53 -12.05,21.07 -11.93,20.61 -11.81,20.14 -11.70,19.67 -11.60,19.20 -11.51,18.73 -11.44,18.25 -11.37,17.78 -11.31,17.30 -11.25,16.83 -11.16,16.36 -11.05,15.90 -10.92,15.45 -10.77,15.00 -10.61,14.56 -10.43,14.13 -10.24,13.70 -10.03,13.28 -9.80,12.86" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e0" from="j20" to="j9" priority="1" numLanes="1" speed="13.89" shape="-47.57,-48.96,0.08 -47.88,-49.36,0.08 -48.19,-49.75,0.08 -48.51,-50.14,0.08 -48.82,-50.52,0.08 -49.14,-50.91,0.08 -49.46,-51.29,0.08 -49.78,-51.68,0.08 -50.10,-52.06,0.08 -50.43,-52.44,0.08 -50.76,-52.82,0.08 -51.08,-53.19,0.08 -51.42,-53.57,0.08 -51.75,-53.94,0.08 -52.08,-54.31,0.08 -52.42,-54.68,0.08 -52.76,-55.05,0.08 -53.10,-55.42,0.08 -53.44,-55.79,0.08 -53.78,-56.15,0.08 -54.12,-56.51,0.08 -54.47,-56.87,0.08 -54.82,-57.23,0.08 -55.17,-57.59,0.08 -55.52,-57.94,0.08 -55.88,-58.30,0.08 -56.23,-58.65,0.08 -56.59,-59.00,0.08 -56.95,-59.35,0.08 -57.31,-59.69,0.08 -58.20,-60.54,0.08 -58.92,-61.24,0.08 -59.63,-61.94,0.08 -59.99,-62.29,0.08 -60.69,-63.00,0.08 -61.39,-63.71,0.08 -62.09,-64.43,0.08 -62.78,-65.16,0.08 -63.12,-65.52,0.08 -63.80,-66.25,0.08 -64.48,-66.99,0.08 -65.15,-67.73,0.08 -65.81,-68.48,0.08 -66.14,-68.86,0.08 -66.80,-69.61,0.08 -67.12,-69.99,0.08 -67.77,-70.75,0.08 -68.41,-71.52,0.08 -69.04,-72.29,0.08 -69.36,-72.68,0.08" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e12" from="j13" to="j21" priority="1" numLanes="1" speed="13.89" shape="58.69,55.52,0.08 58.08,54.68,0.08 57.78,54.28,0.08 57.18,53.48,0.08 56.88,53.08,0.08 56.28,52.28,0.08 55.68,51.48,0.08 55.37,51.09,0.08 54.76,50.29,0.08 54.15,49.50,0.08 53.53,48.72,0.08 53.22,48.32,0.08 51.84,46.58,0.08 50.59,45.01,0.08 49.97,44.23,0.08 49.03,43.07,0.08 48.40,42.29,0.08" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e13" from="j8" to="j14" priority="1" numLanes="1" speed="13.89" width="4.12" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e14" from="j10" to="j9" priority="1" numLanes="2" speed="13.89" shape="-294.90,-327.06,0.08 -84.68,-90.77,0.08 -83.35,-89.27,0.08 -82.69,-88.52,0.08 -81.71,-87.39,0.08 -81.05,-86.64,0.08 -80.07,-85.50,0.08 -79.09,-84.37,0.08 -78.44,-83.61,0.08 -77.79,-82.85,0.08 -76.25,-81.03,0.08 -75.61,-80.26,0.08 -74.64,-79.11,0.08 -73.36,-77.58,0.08 -72.41,-76.42,0.08 -71.77,-75.65,0.08 -71.14,-74.87,0.08 -70.51,-74.10,0.08 -69.36,-72.68,0.08" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e16" from="j24" to="j0" priority="1" numLanes="1" speed="13.89" shape="-28.96,63.27 -29.43,64.09 -29.68,64.53 -30.18,65.39 -30.68,66.25 -31.19,67.11 -31.45,67.54 -31.97,68.40 -32.23,68.82 -32.76,69.68 -33.02,70.10 -34.18,71.94 -34.97,73.22 -35.49,74.07 -36.01,74.92 -36.53,75.78 -37.05,76.64 -37.82,77.92 -38.33,78.78 -38.84,79.64 -39.34,80.51 -161.12,290.18" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e17" from="j17" to="j20" priority="1" numLanes="1" speed="13.89" shape="-20.84,-17.51,0.08 -25.50,-21.92,0.08 -25.86,-22.27,0.08 -26.22,-22.62,0.08 -26.57,-22.97,0.08 -26.93,-23.32,0.08 -27.28,-23.67,0.08 -27.63,-24.03,0.08 -27.98,-24.39,0.08 -28.33,-24.75,0.08 -28.67,-25.11,0.08 -29.02,-25.47,0.08 -29.36,-25.84,0.08 -29.70,-26.21,0.08 -30.04,-26.58,0.08 -30.37,-26.95,0.08 -30.70,-27.32,0.08 -31.04,-27.69,0.08 -31.36,-28.07,0.08 -31.69,-28.45,0.08 -32.02,-28.83,0.08 -32.34,-29.21,0.08 -33.00,-30.00,0.08 -33.64,-30.77,0.08 -33.96,-31.15,0.08 -34.59,-31.93,0.08 -35.22,-32.71,0.08 -35.84,-33.49,0.08 -36.46,-34.28,0.08 -36.77,-34.67,0.08 -37.38,-35.46,0.08 -37.68,-35.86,0.08 -38.29,-36.66,0.08 -41.63,-41.12,0.08 -44.99,-45.57,0.08" width="4.19" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e19" from="j15" to="ring1" priority="1" numLanes="1" speed="13.89" shape="22.61,20.77 22.21,20.47 21.82,20.16 21.42,19.86 21.03,19.55 20.63,19.25 20.23,18.96 19.82,18.67 19.41,18.39 18.99,18.12 18.57,17.87 18.14,17.62 17.70,17.39 17.26,17.17 16.81,16.97 16.36,16.77 15.92,16.56 15.48,16.34 15.05,16.12 14.62,15.89 14.20,15.65 13.79,15.40 13.39,15.13 12.99,14.85 12.61,14.55" width="5.74" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e2" from="j0" to="j1" priority="1" numLanes="1" speed="13.89" shape="-161.12,290.18 -161.53,290.87 -162.03,291.74 -162.29,292.16 -162.81,293.02 -163.07,293.45 -163.59,294.30 -163.86,294.72 -172.07,307.80" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e22" from="ring2" to="j3" priority="1" numLanes="1" speed="13.89" shape="0.68,17.90 0.50,18.34 0.31,18.76 0.10,19.18 -0.13,19.58 -0.38,19.98 -0.64,20.36 -0.92,20.73 -1.21,21.10 -1.52,21.45 -1.86,21.78 -2.23,22.07 -2.60,22.37 -2.96,22.67 -3.31,22.98 -3.65,23.30 -3.99,23.62 -4.32,23.94 -4.65,24.28 -4.97,24.61 -5.28,24.95 -5.59,25.30 -5.89,25.65 -6.17,26.03 -6.44,26.44 -6.69,26.85 -6.95,27.27 -7.20,27.69" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e23" from="j11" to="j10" priority="1" numLanes="2" speed="13.89" width="3.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e25" from="j14" to="j13" priority="1" numLanes="1" speed="13.89" shape="157.04,192.69,0.08 155.85,190.66,0.08 155.09,189.36,0.08 154.58,188.50,0.08 154.07,187.64,0.08 153.31,186.35,0.08 152.28,184.64,0.08 151.50,183.36,0.08 150.46,181.65,0.08 149.93,180.80,0.08 149.41,179.95,0.08 148.88,179.10,0.08 148.35,178.25,0.08 147.82,177.40,0.08 146.75,175.71,0.08 146.22,174.86,0.08 145.41,173.60,0.08 144.33,171.92,0.08 143.79,171.08,0.08 142.97,169.82,0.08 142.42,168.98,0.08 141.87,168.15,0.08 141.32,167.31,0.08 140.77,166.48,0.08 140.22,165.65,0.08 139.10,163.99,0.08 138.54,163.16,0.08 137.98,162.33,0.08 137.42,161.50,0.08 136.57,160.26,0.08 136.01,159.44,0.08 135.44,158.62,0.08 134.87,157.79,0.08 134.01,156.56,0.08 133.15,155.34,0.08 132.57,154.52,0.08 131.71,153.29,0.08 130.54,151.67,0.08 129.96,150.86,0.08 129.38,150.04,0.08 128.79,149.23,0.08 127.91,148.02,0.08 127.02,146.81,0.08 126.42,146.01,0.08 125.53,144.80,0.08 124.64,143.60,0.08 124.04,142.80,0.08 123.43,142.00,0.08 122.53,140.81,0.08 121.92,140.01,0.08 121.32,139.21,0.08 120.40,138.02,0.08 119.18,136.44,0.08 102.73,115.31,0.08 101.81,114.12,0.08 100.59,112.54,0.08 99.99,111.74,0.08 99.38,110.95,0.08 98.47,109.75,0.08 97.87,108.95,0.08 96.97,107.75,0.08 95.78,106.15,0.08 95.18,105.34,0.08 94.29,104.14,0.08 58.69,55.52,0.08" width="4.12" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e26" from="j21" to="j15" priority="1" numLanes="1" speed="13.89" shape="45.73,39.04,0.08 45.33,38.56,0.08 45.00,38.18,0.08 44.35,37.42,0.08 43.70,36.67,0.08 43.37,36.29,0.08 42.70,35.54,0.08 42.03,34.80,0.08 41.36,34.06,0.08 40.68,33.33,0.08 40.00,32.60,0.08 39.31,31.87,0.08 38.61,31.15,0.08 37.91,30.44,0.08 37.21,29.73,0.08 36.45,28.98,0.08 36.10,28.63,0.08 35.74,28.28,0.08 35.38,27.93,0.08 35.02,27.58,0.08 34.66,27.24,0.08 34.30,26.89,0.08 33.93,26.55,0.08 33.56,26.21,0.08 33.20,25.87,0.08 32.83,25.53,0.08 32.46,25.20,0.08 32.09,24.86,0.08 31.71,24.53,0.08 31.34,24.20,0.08 30.96,23.87,0.08 30.59,23.54,0.08 30.21,23.22,0.08 29.83,22.89,0.08 29.45,22.57,0.08 29.06,22.24,0.08 28.68,21.92,0.08 28.29,21.61,0.08 27.91,21.29,0.08 27.52,20.97,0.08 27.13,20.66,0.08 26.74,20.35,0.08 26.35,20.04,0.08 25.95,19.73,0.08 25.56,19.42,0.08" width="4.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e3" from="j6" to="j2" priority="1" numLanes="1" speed="13.89" shape="26.92,17.85,0.08 27.62,18.45,0.08 28.37,19.11,0.08 29.15,19.79,0.08 29.52,20.12,0.08 29.89,20.46,0.08 30.25,20.80,0.08 30.61,21.15,0.08 30.96,21.50,0.08 31.32,21.86,0.08 31.66,22.22,0.08 33.18,23.82,0.08 33.52,24.18,0.08 34.20,24.92,0.08 34.88,25.65,0.08 35.21,26.02,0.08 35.88,26.76,0.08 36.55,27.51,0.08 37.21,28.26,0.08 37.97,29.13,0.08" width="4.50" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e35" from="ring6" to="j18" priority="1" numLanes="1" speed="13.89" shape="4.44,-15.89 4.63,-16.34 4.83,-16.77 5.05,-17.20 5.29,-17.61 5.54,-18.02 5.81,-18.42 6.10,-18.81 6.40,-19.19 6.71,-19.57 7.05,-19.92 7.40,-20.27 7.75,-20.62 8.09,-20.98 8.42,-21.35 8.75,-21.72 9.07,-22.09 9.38,-22.47 9.69,-22.86 9.99,-23.25 10.29,-23.65 10.58,-24.05 10.86,-24.45 11.13,-24.87 11.40,-25.29 11.66,-25.72 11.92,-26.14 12.18,-26.57 12.43,-27.00" width="4.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" spreadType="center">
        <lane index="0" />
    </edge>
    <edge id="e5" from="j3" to="j24" priority="1" numLanes="1" speed="13.89" shape="-9.71,28.08 -13.79,35.72" width="4.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="ring0_1" from="ring0" to="ring1" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="18.69,5.73 17.95,7.78 16.95,9.72 15.72,11.51 14.26,13.13 12.61,14.55" />
    <edge id="ring1_2" from="ring1" to="ring2" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="12.61,14.55 10.85,15.72 8.96,16.66 6.96,17.35 4.89,17.80 2.79,17.98 0.68,17.90" />
    <edge id="ring2_3" from="ring2" to="ring3" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="0.68,17.90 -1.66,17.50 -3.92,16.78 -6.05,15.75 -8.03,14.43 -9.80,12.86" />
    <edge id="ring3_4" from="ring3" to="ring4" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-9.80,12.86 -11.21,11.21 -12.41,9.39 -13.36,7.43 -14.06,5.37 -14.48,3.24 -14.63,1.07 -14.50,-1.10 -14.10,-3.24 -13.42,-5.31" />
    <edge id="ring4_5" from="ring4" to="ring5" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-13.42,-5.31 -12.54,-7.18 -11.44,-8.94 -10.13,-10.54 -8.63,-11.98 -6.97,-13.22" />
    <edge id="ring5_6" from="ring5" to="ring6" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="-6.97,-13.22 -4.89,-14.39 -2.66,-15.26 -0.33,-15.80 2.05,-16.01 4.44,-15.89" />
    <edge id="ring6_7" from="ring6" to="ring7" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="4.44,-15.89 6.62,-15.48 8.73,-14.78 10.73,-13.82 12.59,-12.60 14.27,-11.16" />
    <edge id="ring7_0" from="ring7" to="ring0" priority="3" numLanes="1" speed="8.33" width="4.00" spreadType="center" shape="14.27,-11.16 15.64,-9.65 16.81,-7.98 17.78,-6.19 18.53,-4.30 19.04,-2.33 19.32,-0.31 19.35,1.72 19.14,3.75 18.69,5.73" />
    <roundabout nodes="ring0 ring1 ring2 ring3 ring4 ring5 ring6 ring7" edges="ring0_1 ring1_2 ring2_3 ring3_4 ring4_5 ring5_6 ring6_7 ring7_0" />
</edges>
