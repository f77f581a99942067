<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb4: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<connections version="1.20">
    <connection from="e0r" to="ring2_3" fromLane="0" toLane="0" speed="4.06" />
    <connection from="e10r" to="e4r" fromLane="0" toLane="0" shape="-29.40,-0.94 -28.90,-0.93 -28.40,-0.92 -27.90,-0.91 -27.41,-0.91 -26.91,-0.91 -26.41,-0.92 -25.91,-0.94 -25.42,-0.96 -24.92,-0.99 -24.43,-1.02 -23.93,-1.07 -23.44,-1.13 -22.95,-1.20 -22.47,-1.30 -21.99,-1.40 -21.50,-1.52 -21.03,-1.66 -20.55,-1.80 -20.08,-1.96" speed="6.18" />
    <connection from="e11" to="e24" fromLane="0" toLane="0" shape="2.84,-22.48 3.02,-22.93 3.19,-23.38 3.35,-23.83 3.50,-24.29 3.63,-24.75 3.76,-25.20 3.87,-25.67 3.97,-26.13 4.07,-26.60 4.15,-27.06 4.22,-27.53 4.28,-28.01 4.34,-28.48 4.39,-28.96 4.43,-29.44 4.47,-29.92 4.50,-30.41" speed="6.33" />
    <connection from="e12" to="e0r" fromLane="0" toLane="0" shape="-3.25,36.60 -3.12,36.13 -2.99,35.66 -2.87,35.19 -2.75,34.72 -2.64,34.26 -2.53,33.79 -2.43,33.32 -2.34,32.85 -2.25,32.39 -2.17,31.92 -2.11,31.44 -2.05,30.97 -2.00,30.50 -1.97,30.02 -1.94,29.55 -1.94,29.07 -1.94,28.59 -1.95,28.11 -1.98,27.63 -2.01,27.15 -2.06,26.67" speed="6.57" />
    <connection from="e17r" to="e25r" fromLane="0" toLane="0" shape="8.00,-30.19 7.95,-29.69 7.91,-29.20 7.87,-28.70 7.83,-28.20 7.80,-27.71 7.79,-27.21 7.78,-26.72 7.79,-26.23 7.81,-25.74 7.85,-25.25 7.91,-24.76 8.00,-24.28 8.10,-23.81 8.22,-23.34 8.36,-22.87 8.52,-22.41 8.70,-21.95" speed="5.12" />
    <connection from="e20" to="e20_to_e5r_0" fromLane="0" toLane="0" speed="10.34" />
    <connection from="e20_to_e5r_0" to="e5r_0" fromLane="0" toLane="0" speed="4.10" />
    <connection from="e20r" to="e8r" fromLane="0" toLane="0" speed="7.26" />
    <connection from="e23" to="e12r" fromLane="0" toLane="0" shape="3.66,26.87 3.45,27.31 3.24,27.76 3.03,28.20 2.83,28.65 2.64,29.10 2.45,29.55 2.27,30.00 2.09,30.45 1.91,30.91 1.74,31.36 1.57,31.82 1.41,32.28 1.25,32.74 1.10,33.21 0.95,33.67 0.81,34.14 0.67,34.60 0.53,35.07 0.40,35.54 0.26,36.01 0.13,36.49 0.01,36.96 -0.12,37.44" speed="8.43" />
    <connection from="e25r" to="ring6_7" fromLane="0" toLane="0" speed="4.13" />
    <connection from="e26" to="e6" fromLane="0" toLane="0" speed="10.85" />
    <connection from="e4r" to="ring4_5" fromLane="0" toLane="0" speed="4.05" />
    <connection from="e5r_0" to="ring0_1" fromLane="0" toLane="0" speed="4.16" />
    <connection from="e6" to="e8" fromLane="0" toLane="0" speed="11.82" />
    <connection from="e6r" to="e26r" fromLane="0" toLane="0" />
    <connection from="e8" to="e20" fromLane="0" toLane="0" />
    <connection from="e8r" to="e6r" fromLane="0" toLane="0" />
    <connection from="e9" to="e10" fromLane="0" toLane="0" shape="-21.57,3.33 -22.04,3.21 -22.50,3.10 -22.97,2.99 -23.43,2.88 -23.89,2.79 -24.36,2.69 -24.82,2.61 -25.29,2.54 -25.76,2.48 -26.23,2.42 -26.71,2.37 -27.18,2.32 -27.66,2.28 -28.14,2.23 -28.62,2.20 -29.10,2.16 -29.58,2.13" speed="8.74" />
    <connection from="ring0_1" to="e23" fromLane="0" toLane="0" speed="3.92" />
    <connection from="ring0_1" to="ring1_2" fromLane="0" toLane="0" speed="4.94" />
    <connection from="ring1_2" to="ring2_3" fromLane="0" toLane="0" speed="5.71" />
    <connection from="ring2_3" to="e9" fromLane="0" toLane="0" speed="4.80" />
    <connection from="ring2_3" to="ring3_4" fromLane="0" toLane="0" speed="5.35" />
    <connection from="ring3_4" to="ring4_5" fromLane="0" toLane="0" speed="5.21" />
    <connection from="ring4_5" to="e11" fromLane="0" toLane="0" speed="4.63" />
    <connection from="ring4_5" to="ring5_6" fromLane="0" toLane="0" speed="4.96" />
    <connection from="ring5_6" to="ring6_7" fromLane="0" toLane="0" speed="5.18" />
    <connection from="ring6_7" to="e20r" fromLane="0" toLane="0" speed="3.80" />
    <connection from="ring6_7" to="ring7_0" fromLane="0" toLane="0" speed="5.26" />
    <connection from="ring7_0" to="ring0_1" fromLane="0" toLane="0" speed="5.28" />
</connections>
