<?xml version="1.0" encoding="UTF-8"?>
<!-- rdb2: project network source, written by tools/author_networks.py from facts measured on the reference map; edit by hand or re-run the tool -->
<nodes version="1.20">
    <location netOffset="0.00,0.00" convBoundary="-298.64,-331.26,163.10,307.80" origBoundary="0.000000,0.000000,0.000000,0.000000" projParameter="+proj=tmerc +lat_0=52.38910106975534 +lon_0=10.73518457232725 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +geoidgrids=egm96_15.gtx +vunits=m +no_defs " />
    <node id="j8" x="163.10" y="203.10" z="0.08" type="priority" />
    <node id="j9" x="-69.36" y="-72.68" z="0.08" type="priority" />
    <node id="j22" x="72.13" y="-141.14" z="0.04" type="priority" />
    <node id="j0" x="-161.12" y="290.18" type="priority" />
    <node id="j1" x="-172.07" y="307.80" type="priority" />
    <node id="j23" x="-25.46" y="-26.86" z="0.08" type="priority" />
    <node id="j24" x="-21.37" y="49.10" type="priority" />
    <node id="j10" x="-294.90" y="-327.06" z="0.08" type="priority" />
    <node id="j11" x="-298.64" y="-331.26" z="0.08" type="priority" />
    <node id="j25" x="18.64" y="-38.77" z="0.06" type="priority" />
    <node id="j12" x="21.01" y="-35.91" z="0.04" type="priority" />
    <node id="j13" x="58.69" y="55.52" z="0.08" type="priority" />
    <node id="j14" x="157.04" y="192.69" z="0.08" type="priority" />
    <node id="j15" x="25.56" y="19.42" z="0.08" type="priority" />
    <node id="j16" x="16.51" y="-25.41" z="0.04" type="priority" />
    <node id="j2" x="37.97" y="29.13" z="0.08" type="priority" />
    <node id="j17" x="-20.84" y="-17.51" z="0.08" type="priority" />
    <node id="j18" x="14.37" y="-26.06" z="0.04" type="priority" />
    <node id="j19" x="-4.42" y="-23.72" z="0.08" type="priority" />
    <node id="j20" x="-46.26" y="-47.24" z="0.08" type="priority" />
    <node id="j21" x="47.06" y="40.66" z="0.08" type="priority" />
    <node id="j3" x="-9.71" y="28.08" type="priority" />
    <node id="j4" x="-16.31" y="-15.58" z="0.08" type="priority" />
    <node id="j5" x="107.68" y="-216.73" z="0.04" type="priority" />
    <node id="j6" x="26.92" y="17.85" z="0.08" type="priority" />
    <node id="j7" x="-12.06" y="27.02" type="priority" />
    <node id="ring0" x="18.69" y="5.73" type="priority" />
    <node id="ring1" x="12.61" y="14.55" type="priority" />
    <node id="ring2" x="0.68" y="17.90" type="priority" />
    <node id="ring3" x="-9.80" y="12.86" type="priority" />
    <node id="ring4" x="-13.42" y="-5.31" type="priority" />
    <node id="ring5" x="-6.97" y="-13.22" type="priority" />
    <node id="ring6" x="4.44" y="-15.89" type="priority" />
    <node id="ring7" x="14.27" y="-11.16" type="priority" />
</nodes>
