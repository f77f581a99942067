<?xml version="1.0" encoding="UTF-8"?>
<!-- neuweiler: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<edges version="1.20">
    <edge id="e0r" from="j3" to="j1" priority="1" numLanes="2" speed="13.89">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.35" shape="23.64,-25.60 13.00,-22.78" />
        <lane index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.35" shape="22.78,-28.84 12.15,-26.02" />
    </edge>
    <edge id="e1r" from="j0" to="j3" priority="1" numLanes="1" speed="13.89" shape="52.10,-39.20 26.00,-32.30">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="4.60" shape="53.10,-35.43 30.86,-29.55" />
    </edge>
    <edge id="e13r" from="j0" to="j2" priority="1" numLanes="2" speed="8.33" shape="66.30,-51.84 66.46,-52.42 66.61,-52.89 66.78,-53.36 66.97,-53.83 67.17,-54.28 67.40,-54.73 67.64,-55.16 67.91,-55.59 68.19,-56.00 68.48,-56.41" width="4.65" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e17r" from="j2" to="j4" priority="1" numLanes="2" speed="8.33" shape="82.31,-62.69 82.90,-62.61 83.39,-62.53 83.88,-62.44 84.37,-62.32 84.86,-62.20 85.34,-62.06 85.81,-61.91 86.28,-61.74 86.75,-61.56 87.21,-61.36 87.66,-61.15 88.11,-60.93 88.55,-60.69 88.99,-60.45 89.41,-60.19 89.83,-59.91 90.24,-59.63 90.64,-59.33 91.04,-59.02 91.42,-58.70 91.79,-58.37 92.23,-57.96" width="4.65" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e2r" from="j3" to="j5" priority="1" numLanes="1" speed="13.89" shape="24.35,-38.58 35.36,-41.90 36.32,-42.19 37.27,-42.48 37.75,-42.63 38.23,-42.79 38.70,-42.94 39.18,-43.10 39.65,-43.27 40.12,-43.43 40.59,-43.60 41.06,-43.78 41.52,-43.96 41.98,-44.15 42.45,-44.35 42.90,-44.55 43.36,-44.76 43.81,-44.97 44.26,-45.19 44.70,-45.42 45.14,-45.66 45.58,-45.91 46.00,-46.16 46.43,-46.43 46.85,-46.70 47.26,-46.98 47.67,-47.27 48.07,-47.56 48.47,-47.87 48.86,-48.18 49.25,-48.50 49.63,-48.83 50.00,-49.16 50.36,-49.50 50.72,-49.85 51.07,-50.20 51.42,-50.57 51.76,-50.93 52.09,-51.31 52.41,-51.69 52.73,-52.08 53.04,-52.47 53.34,-52.87 53.63,-53.28 53.91,-53.69 54.19,-54.11 54.46,-54.53 54.72,-54.95 54.97,-55.39 55.21,-55.82 55.45,-56.26 55.68,-56.71 55.90,-57.16 56.12,-57.61 56.33,-58.06 56.54,-58.51 56.95,-59.42 57.56,-60.79 57.76,-61.25 57.96,-61.71 58.16,-62.17 58.35,-62.63 58.54,-63.10 58.72,-63.56 58.89,-64.03 59.06,-64.50 59.22,-64.98 59.37,-65.45 59.51,-65.93 59.64,-66.41 59.77,-66.90 59.89,-67.38 59.99,-67.87 60.09,-68.36 60.18,-68.85 60.27,-69.35 60.34,-69.84 60.41,-70.34 60.46,-70.83 60.51,-71.33 60.55,-71.83 60.58,-72.33 60.60,-72.83 60.61,-73.33 60.61,-73.83 60.61,-74.33 60.59,-74.83 60.57,-75.33 60.54,-75.83 60.50,-76.33 60.45,-76.82 60.39,-77.32 60.32,-77.82 60.25,-78.31 60.16,-78.80 60.07,-79.29 59.97,-79.78 59.86,-80.27 59.74,-80.76 59.61,-81.24 59.48,-81.72 59.33,-82.20 59.18,-82.68 59.02,-83.15 58.85,-83.62 58.67,-84.09 58.49,-84.55 57.22,-87.63" width="5.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e21r" from="j4" to="j6" priority="1" numLanes="2" speed="8.33" shape="96.43,-43.07 96.27,-42.50 96.12,-42.02 95.96,-41.55 95.78,-41.08 95.58,-40.62 95.37,-40.16 95.15,-39.72 94.91,-39.28 94.65,-38.85 94.39,-38.43 94.10,-38.01 93.81,-37.61 93.69,-37.45" width="4.65" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e25r" from="j6" to="j0" priority="1" numLanes="2" speed="8.33" shape="80.30,-31.66 79.80,-31.71 79.31,-31.76 78.81,-31.81 78.31,-31.88 77.82,-31.95 77.33,-32.04 76.84,-32.14 76.35,-32.26 75.77,-32.43 75.30,-32.59 74.84,-32.78 74.38,-32.98 73.93,-33.20 73.50,-33.45 73.07,-33.71 72.66,-33.99 72.25,-34.28 71.86,-34.60 71.49,-34.93 71.35,-35.05" width="4.65" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
        <lane index="1" />
    </edge>
    <edge id="e3r" from="j2" to="j7" priority="1" numLanes="1" speed="13.89" shape="69.90,-72.40 62.29,-89.92">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="5.50" shape="65.54,-70.51 57.93,-88.03" />
    </edge>
    <edge id="e4r" from="j8" to="j10" priority="1" numLanes="1" speed="13.89" shape="68.41,-92.43 68.63,-91.98 68.85,-91.53 69.08,-91.09 69.31,-90.64 69.55,-90.20 69.80,-89.77 70.05,-89.34 70.31,-88.91 70.58,-88.49 70.86,-88.07 71.14,-87.66 71.42,-87.25 71.72,-86.84 72.01,-86.44 72.32,-86.05 72.63,-85.66 72.95,-85.27 73.27,-84.89 73.60,-84.51 73.94,-84.14 74.28,-83.78 74.62,-83.41 74.98,-83.06 75.33,-82.71 75.70,-82.37 76.06,-82.03 76.44,-81.70 76.82,-81.37 77.20,-81.05 77.59,-80.73 77.98,-80.42 78.38,-80.12 78.78,-79.82 79.19,-79.53 79.60,-79.25 80.02,-78.97 80.44,-78.70 81.79,-77.85 82.64,-77.31 83.48,-76.78 84.33,-76.26 85.19,-75.74 85.61,-75.48 86.04,-75.22 86.47,-74.97 86.90,-74.71 87.34,-74.46 87.77,-74.21 88.21,-73.97 88.64,-73.72 89.08,-73.48 89.52,-73.25 89.96,-73.01 90.41,-72.78 90.85,-72.56 91.30,-72.33 91.75,-72.11 92.20,-71.90 92.65,-71.68 93.11,-71.47 93.56,-71.27 94.02,-71.07 94.48,-70.87 94.94,-70.67 95.40,-70.48 95.87,-70.30 96.33,-70.11 96.80,-69.93 97.27,-69.76 97.74,-69.58 98.21,-69.42 98.68,-69.25 99.15,-69.09 99.63,-68.93 100.10,-68.78 100.58,-68.63 101.06,-68.49 101.54,-68.34 102.02,-68.21 102.50,-68.07 102.98,-67.94 103.47,-67.82 103.95,-67.69 104.44,-67.57 104.92,-67.46 105.41,-67.35 105.90,-67.24 106.39,-67.14 106.88,-67.04 107.37,-66.94 107.86,-66.85 108.35,-66.77 108.85,-66.68 109.34,-66.60 109.83,-66.53 110.33,-66.46 110.82,-66.39 111.32,-66.33 111.82,-66.27 112.31,-66.21 112.81,-66.16 113.31,-66.11 113.81,-66.07 114.31,-66.03 114.80,-65.99 115.30,-65.96 115.80,-65.93 116.30,-65.91 116.80,-65.89 117.30,-65.87 117.80,-65.86 118.30,-65.85 119.40,-65.84 119.90,-65.84 120.40,-65.84 120.90,-65.84 121.40,-65.85 121.90,-65.86 122.40,-65.88 122.90,-65.90 123.40,-65.93 123.67,-65.95 124.17,-65.99 124.66,-66.04 125.16,-66.10 125.66,-66.17 126.15,-66.24 126.64,-66.33 127.14,-66.42 127.63,-66.52 128.11,-66.62 128.60,-66.74 129.08,-66.86 129.57,-66.99 130.05,-67.13 130.52,-67.28 131.00,-67.44 131.47,-67.60 131.94,-67.77" width="5.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e5r" from="j10" to="j9" priority="1" numLanes="2" speed="13.89">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="4.00" shape="135.04,-70.94 146.30,-75.10" />
        <lane index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="3.60" shape="136.35,-67.38 147.61,-71.53" />
    </edge>
    <edge id="e6r" from="j4" to="j10" priority="1" numLanes="1" speed="13.89" shape="110.20,-54.49 133.65,-63.15">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="5.00" shape="108.33,-59.56 128.03,-66.83" />
    </edge>
    <edge id="e7r" from="j10" to="j11" priority="1" numLanes="1" speed="13.89" shape="135.98,-56.87 134.10,-56.18 133.17,-55.83 132.23,-55.48 131.30,-55.12 130.83,-54.94 130.36,-54.76 129.90,-54.57 129.44,-54.38 128.97,-54.19 128.51,-54.00 128.05,-53.80 127.59,-53.61 127.14,-53.40 126.68,-53.20 126.23,-52.99 125.78,-52.77 125.33,-52.56 124.88,-52.33 124.43,-52.11 123.99,-51.87 123.55,-51.64 123.11,-51.40 122.68,-51.15 122.24,-50.90 121.82,-50.64 121.39,-50.38 120.97,-50.11 120.55,-49.83 120.14,-49.55 119.73,-49.26 119.33,-48.97 118.93,-48.66 118.53,-48.36 118.15,-48.04 117.76,-47.72 117.39,-47.39 117.01,-47.06 116.65,-46.72 116.29,-46.37 115.94,-46.01 115.60,-45.65 115.26,-45.28 114.93,-44.90 114.61,-44.52 114.29,-44.13 113.99,-43.74 113.69,-43.34 113.39,-42.93 113.11,-42.52 112.84,-42.10 112.57,-41.68 112.04,-40.83 111.78,-40.40 111.52,-39.97 111.27,-39.54 111.02,-39.11 110.78,-38.67 110.54,-38.23 110.30,-37.79 110.07,-37.35 109.84,-36.91 109.62,-36.46 109.40,-36.01 109.18,-35.56 108.97,-35.11 108.76,-34.65 108.56,-34.19 108.36,-33.73 108.17,-33.27 107.98,-32.81 107.80,-32.34 107.62,-31.88 107.44,-31.41 107.27,-30.94 107.10,-30.47 106.94,-30.00 106.78,-29.52 106.63,-29.05 106.48,-28.57 106.33,-28.09 106.19,-27.61 106.06,-27.13 105.93,-26.65 105.80,-26.16 105.68,-25.68 105.56,-25.19 105.45,-24.70 105.34,-24.22 105.24,-23.73 105.14,-23.24 105.05,-22.75 104.94,-22.16 104.85,-21.66 104.77,-21.17 104.69,-20.68 104.62,-20.13 104.56,-19.63 104.51,-19.14 104.47,-18.64 104.43,-18.14 104.41,-17.64 104.40,-17.14 104.39,-16.64 104.40,-16.14 104.41,-15.64 104.43,-15.14 104.47,-14.64 104.51,-14.14 104.56,-13.65 104.62,-13.15 104.69,-12.65 104.76,-12.16 104.85,-11.67 104.94,-11.18 105.05,-10.69 105.16,-10.20 105.28,-9.72 105.41,-9.23 105.55,-8.75 105.69,-8.27 105.84,-7.79 105.99,-7.32 106.15,-6.84 106.32,-6.37 106.48,-5.90 106.65,-5.43 106.83,-4.96 107.01,-4.50 107.18,-4.03 107.69,-2.72" width="5.00" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e8r" from="j6" to="j12" priority="1" numLanes="1" speed="13.89" shape="93.50,-21.09 102.41,-0.48">
        <lane index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" width="4.80" shape="97.72,-22.92 106.63,-2.31" />
    </edge>
    <edge id="e9r" from="j13" to="j3" priority="1" numLanes="1" speed="13.89" shape="96.90,1.90 96.66,1.35 96.46,0.89 96.25,0.44 96.04,-0.01 95.82,-0.46 95.59,-0.91 95.36,-1.35 95.12,-1.79 94.87,-2.22 94.62,-2.66 94.36,-3.09 94.10,-3.51 93.83,-3.93 93.55,-4.35 93.27,-4.76 92.98,-5.17 92.69,-5.58 92.39,-5.98 92.09,-6.38 91.78,-6.77 91.47,-7.16 91.15,-7.54 90.82,-7.92 90.49,-8.29 90.15,-8.67 89.81,-9.03 89.47,-9.39 89.11,-9.75 88.76,-10.10 88.40,-10.44 88.03,-10.78 87.66,-11.12 87.28,-11.45 86.90,-11.77 86.52,-12.09 86.13,-12.41 85.74,-12.72 84.55,-13.64 83.76,-14.25 82.97,-14.85 82.17,-15.46 81.37,-16.06 80.97,-16.36 80.56,-16.65 80.16,-16.95 79.75,-17.24 79.35,-17.53 78.94,-17.81 78.52,-18.10 78.11,-18.38 77.70,-18.66 77.28,-18.94 76.86,-19.21 76.44,-19.48 76.02,-19.75 75.59,-20.01 75.17,-20.27 74.74,-20.53 74.31,-20.79 73.88,-21.04 73.44,-21.29 73.01,-21.53 72.57,-21.78 72.13,-22.02 71.69,-22.25 71.25,-22.49 70.81,-22.72 70.36,-22.95 69.92,-23.17 69.47,-23.39 69.02,-23.61 68.57,-23.83 68.11,-24.04 67.66,-24.25 67.20,-24.45 66.75,-24.66 66.29,-24.86 65.83,-25.05 65.37,-25.24 64.91,-25.43 64.44,-25.62 63.98,-25.80 63.51,-25.98 63.04,-26.16 62.57,-26.33 62.10,-26.50 61.63,-26.67 61.16,-26.83 60.68,-26.99 60.21,-27.15 59.73,-27.30 59.26,-27.45 58.78,-27.60 57.34,-28.04 56.86,-28.18 56.19,-28.37 55.71,-28.50 55.23,-28.63 54.74,-28.76 54.26,-28.87 53.77,-28.99 53.28,-29.10 52.79,-29.20 52.30,-29.30 51.81,-29.40 51.32,-29.49 50.83,-29.58 50.33,-29.66 49.84,-29.74 49.35,-29.81 48.85,-29.88 48.35,-29.94 47.86,-30.00 47.36,-30.05 46.86,-30.10 46.37,-30.14 45.87,-30.18 45.37,-30.22 44.87,-30.25 44.37,-30.27 43.87,-30.29 43.37,-30.31 42.87,-30.32 42.37,-30.33 41.87,-30.33 41.37,-30.33 40.87,-30.32 40.37,-30.30 39.87,-30.29 39.37,-30.26 38.87,-30.24 38.37,-30.21 37.87,-30.17 37.38,-30.13 36.88,-30.08 36.38,-30.03 35.88,-29.98 35.39,-29.92 34.89,-29.85 34.40,-29.78 33.90,-29.71 33.41,-29.63 32.92,-29.54 32.42,-29.46 31.93,-29.36 31.44,-29.27 30.95,-29.17 30.46,-29.06 29.97,-28.95 29.49,-28.84 29.00,-28.73 28.03,-28.50 27.05,-28.27" width="5.30" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" />
    </edge>
    <edge id="e0" from="j1" to="j3" priority="1" numLanes="3" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.60" />
        <lane index="1" width="3.30" />
        <lane index="2" width="3.20" />
    </edge>
    <edge id="e1" from="j3" to="j0" priority="1" numLanes="2" speed="13.89" shape="26.00,-32.30 52.10,-39.20" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.90" />
        <lane index="1" width="3.50" />
    </edge>
    <edge id="e3" from="j7" to="j2" priority="1" numLanes="2" speed="13.89" shape="62.29,-89.92 69.90,-72.40" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="4.20" />
        <lane index="1" width="3.80" />
    </edge>
    <edge id="e5" from="j9" to="j10" priority="1" numLanes="3" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.20" />
        <lane index="1" width="3.50" />
        <lane index="2" width="3.20" />
    </edge>
    <edge id="e6" from="j10" to="j4" priority="1" numLanes="2" speed="13.89" shape="133.65,-63.15 110.20,-54.49" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="3.60" />
        <lane index="1" width="3.38" />
    </edge>
    <edge id="e8" from="j12" to="j6" priority="1" numLanes="2" speed="13.89" shape="102.41,-0.48 93.50,-21.09" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone">
        <lane index="0" width="4.40" />
        <lane index="1" width="3.60" />
    </edge>
    <roundabout nodes="j0 j2 j4 j6" edges="e13r e17r e21r e25r" />
</edges>
