<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3 vehicle types. No vehicles and no routes: ecosim finds the ring, adds routes that
     start on each edge and go round it 40 times (Route::add), and adds the vehicles itself. -->
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="car" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0"
           speedFactor="1" speedDev="0" maxSpeed="40" tau="1" color="yellow"/>
    <vType id="ego" length="6" width="2" minGap="2.5" accel="5" decel="5" emergencyDecel="9" sigma="0"
           speedFactor="1" speedDev="0" maxSpeed="40" tau="1" color="red"/>
</routes>
