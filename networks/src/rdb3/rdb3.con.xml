<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb3: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<connections version="1.20">
    <connection from="e10r" to="e1r" fromLane="0" toLane="0" />
    <connection from="e17r" to="e24r" fromLane="0" toLane="0" />
    <connection from="e18r" to="e2r" fromLane="0" toLane="0" shape="33.49,11.65 31.54,10.85 31.08,10.69 30.61,10.53 30.14,10.38 29.68,10.22 29.21,10.07 28.74,9.92 28.27,9.77 27.80,9.62 27.33,9.48 26.86,9.33 26.39,9.19 25.92,9.05 25.45,8.91 24.97,8.77 24.50,8.64 24.03,8.50 23.55,8.37 23.08,8.24 22.60,8.11 22.12,7.99 21.65,7.86 21.17,7.74 20.69,7.62 20.22,7.50 14.83,6.19 14.35,6.08 13.88,5.97 13.40,5.87 12.92,5.76 12.44,5.66 12.05,5.59" />
    <connection from="e2r" to="e14r" fromLane="0" toLane="0" />
    <connection from="e24r" to="e27r" fromLane="0" toLane="0" />
    <connection from="e27r" to="e12r" fromLane="0" toLane="0" />
    <connection from="e9r" to="e4r" fromLane="0" toLane="0" />
    <connection from="e1" to="e10" fromLane="0" toLane="0" />
    <connection from="e11" to="e25" fromLane="0" toLane="0" />
    <connection from="e16" to="e20" fromLane="0" toLane="0" />
    <connection from="e19" to="e26" fromLane="0" toLane="0" />
    <connection from="e20" to="e18" fromLane="0" toLane="0" shape="13.05,0.02 13.62,0.25 16.28,1.24 16.74,1.41 17.67,1.76 18.13,1.93 19.06,2.29 19.98,2.65 20.90,3.01 21.82,3.37 22.28,3.55 23.20,3.91 24.13,4.27 24.59,4.44 25.51,4.79 30.79,6.57 32.78,7.23 34.78,7.84" />
    <connection from="e25" to="e8r" fromLane="0" toLane="0" shape="-11.42,-34.95 -10.94,-36.82 -10.69,-37.80 -10.31,-39.25 -10.05,-40.23 -9.66,-41.68 -9.39,-42.65 -9.13,-43.62 -8.86,-44.59 -8.45,-46.04 -8.17,-47.01 -7.68,-48.70 -7.54,-49.17 -7.27,-50.13 -7.00,-51.09 -6.74,-52.05 -6.61,-52.52 -6.35,-53.48 -6.22,-53.96 -5.97,-54.92 -5.85,-55.40 -5.60,-56.37 -5.35,-57.33 -5.11,-58.29 -4.88,-59.26 -4.65,-60.22 -4.53,-60.70 -4.30,-61.67 -4.19,-62.16 -3.71,-64.21" />
    <connection from="e26" to="e21" fromLane="0" toLane="0" />
    <connection from="e28" to="e11" fromLane="0" toLane="0" />
    <connection from="e8" to="e17r" fromLane="0" toLane="0" shape="-0.31,-63.41 -0.78,-61.37 -0.91,-60.78 -1.25,-59.33 -1.67,-57.52 -1.89,-56.55 -2.22,-55.09 -2.43,-54.12 -2.76,-52.66 -2.97,-51.69 -3.18,-50.72 -3.39,-49.74 -3.60,-48.77 -3.91,-47.30 -4.09,-46.45 -4.29,-45.48 -4.48,-44.50 -4.67,-43.53 -4.86,-42.55 -5.04,-41.57 -5.22,-40.60 -5.48,-39.13 -5.64,-38.15 -5.80,-37.17 -6.03,-35.69 -6.11,-35.20 -6.26,-34.22" />
    <connection from="e14r" to="ring0_1" fromLane="0" toLane="0" />
    <connection from="e4r" to="ring2_3" fromLane="0" toLane="0" />
    <connection from="e1r" to="ring4_5" fromLane="0" toLane="0" />
    <connection from="e12r" to="ring6_7" fromLane="0" toLane="0" />
</connections>
