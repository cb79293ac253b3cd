<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3 vehicle types and ring routes. No vehicles: ecosim adds them through libsumo
     (Vehicle::add(id, "from_eK", "car"|"ego", "now", lane, pos, speed)).
     Each route starts on its edge and goes round the ring; repeat="20" gives 20 x 500 m = 10 km,
     enough for a 200 s episode at 27 m/s (5.4 km) with margin. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0"
           speedFactor="1" speedDev="0" maxSpeed="40" tau="1" color="yellow"/>
    <vType id="ego" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0"
           speedFactor="1" speedDev="0" maxSpeed="40" tau="1" color="red"/>

    <route id="from_e0" edges="e0 e1 e2 e3" repeat="20"/>
    <route id="from_e1" edges="e1 e2 e3 e0" repeat="20"/>
    <route id="from_e2" edges="e2 e3 e0 e1" repeat="20"/>
    <route id="from_e3" edges="e3 e0 e1 e2" repeat="20"/>
</routes>
