<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb4: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<connections version="1.20">
    <connection from="e10r" to="e4r" fromLane="0" toLane="0" shape="-29.40,-0.94 -27.29,-1.05 -26.58,-0.99 -26.11,-0.97 -25.65,-0.95 -25.32,-0.95 -24.85,-0.97 -24.40,-0.99 -23.94,-1.03 -23.49,-1.09 -23.04,-1.16 -22.59,-1.24 -22.14,-1.33 -21.70,-1.44 -21.26,-1.56 -20.82,-1.70 -20.38,-1.84 -20.08,-1.96" />
    <connection from="e17r" to="e24r" fromLane="0" toLane="0" />
    <connection from="e20r" to="e8r" fromLane="0" toLane="0" />
    <connection from="e24r" to="e25r" fromLane="0" toLane="0" shape="7.82,-30.20 7.81,-28.65 7.78,-28.09 7.72,-27.20 7.70,-26.75 7.70,-26.30 7.71,-26.14 7.72,-25.88 7.75,-25.44 7.81,-25.00 7.88,-24.57 7.96,-24.14 8.07,-23.72 8.19,-23.30 8.32,-22.88 8.48,-22.45 8.70,-21.95" />
    <connection from="e6r" to="e26r" fromLane="0" toLane="0" />
    <connection from="e8r" to="e6r" fromLane="0" toLane="0" />
    <connection from="e11" to="e24" fromLane="0" toLane="0" shape="2.84,-22.48 2.88,-22.56 3.06,-23.00 3.22,-23.42 3.37,-23.84 3.51,-24.27 3.64,-24.71 3.76,-25.14 3.88,-25.58 3.98,-26.03 4.05,-26.35 4.07,-26.46 4.16,-26.92 4.23,-27.38 4.36,-28.32 4.40,-28.88 4.50,-30.41" />
    <connection from="e12" to="e0r" fromLane="0" toLane="0" shape="-3.25,36.60 -2.71,34.57 -2.61,34.19 -2.54,33.93 -2.43,33.47 -2.34,33.01 -2.25,32.56 -2.17,32.10 -2.11,31.64 -2.05,31.18 -2.01,30.71 -1.98,30.25 -1.95,29.79 -1.94,29.32 -1.94,28.86 -1.94,28.40 -1.96,27.93 -1.99,27.47 -2.02,27.01 -2.07,26.55 -2.13,26.07 -2.06,26.67" />
    <connection from="e23" to="e12r" fromLane="0" toLane="0" shape="3.66,26.87 3.33,27.57 3.13,28.01 2.93,28.46 2.73,28.91 2.54,29.37 2.35,29.82 2.16,30.28 1.98,30.73 1.80,31.19 1.63,31.65 1.46,32.12 1.29,32.58 1.13,33.05 1.01,33.42 0.98,33.51 0.83,33.99 0.69,34.46 0.55,34.93 0.42,35.41 -0.12,37.44" />
    <connection from="e24" to="e17" fromLane="0" toLane="0" />
    <connection from="e26" to="e6" fromLane="0" toLane="0" />
    <connection from="e6" to="e8" fromLane="0" toLane="0" />
    <connection from="e8" to="e20" fromLane="0" toLane="0" />
    <connection from="e9" to="e10" fromLane="0" toLane="0" shape="-22.05,3.21 -19.85,3.62 -20.32,3.49 -20.79,3.36 -21.26,3.24 -21.73,3.13 -22.20,3.02 -22.68,2.91 -23.15,2.82 -23.63,2.72 -24.11,2.64 -24.59,2.56 -25.07,2.49 -25.46,2.44 -25.54,2.43 -26.03,2.37 -26.52,2.32 -27.00,2.28 -27.49,2.25 -29.58,2.13" />
    <connection from="e5r_1" to="ring0_1" fromLane="0" toLane="0" />
    <connection from="e0r" to="ring2_3" fromLane="0" toLane="0" />
    <connection from="e4r" to="ring4_5" fromLane="0" toLane="0" />
    <connection from="e25r" to="ring6_7" fromLane="0" toLane="0" />
</connections>
