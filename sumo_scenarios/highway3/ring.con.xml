<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3: closed one-way ring, circumference 2100.0 m, radius 2100/(2*pi) = 334.2254 m, centre (200, 200).
     Counter-clockwise; source for tools/make-network.sh. The circumference is calibrated (issue 18;
     adjusted once, issue 30: docs/world.md); tools/make_ring.py 2100 writes the same geometry. -->
<!-- Lane i of each edge continues on lane i of the next edge (i = 0, 1, 2); nothing else. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <connection from="e0" to="e1" fromLane="0" toLane="0"/>
    <connection from="e0" to="e1" fromLane="1" toLane="1"/>
    <connection from="e0" to="e1" fromLane="2" toLane="2"/>
    <connection from="e1" to="e2" fromLane="0" toLane="0"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1"/>
    <connection from="e1" to="e2" fromLane="2" toLane="2"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0"/>
    <connection from="e2" to="e3" fromLane="1" toLane="1"/>
    <connection from="e2" to="e3" fromLane="2" toLane="2"/>
    <connection from="e3" to="e0" fromLane="0" toLane="0"/>
    <connection from="e3" to="e0" fromLane="1" toLane="1"/>
    <connection from="e3" to="e0" fromLane="2" toLane="2"/>
</connections>
