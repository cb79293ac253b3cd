<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3: closed one-way ring, circumference 2100.0 m, radius 2100/(2*pi) = 334.2254 m, centre (200, 200).
     Counter-clockwise; source for tools/make-network.sh. The circumference is calibrated (issue 18;
     adjusted once, issue 30: docs/world.md); tools/make_ring.py 2100 writes the same geometry. -->
<!-- Each node has a custom shape: a radial line across the road, so netconvert cuts the edges exactly at
     the node and consecutive lanes meet without a geometric gap. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="534.2254" y="200.0000" type="priority" shape="527.2254,200.0000 541.2254,200.0000"/>
    <node id="n1" x="200.0000" y="534.2254" type="priority" shape="200.0000,527.2254 200.0000,541.2254"/>
    <node id="n2" x="-134.2254" y="200.0000" type="priority" shape="-127.2254,200.0000 -141.2254,200.0000"/>
    <node id="n3" x="200.0000" y="-134.2254" type="priority" shape="200.0000,-127.2254 200.0000,-141.2254"/>
</nodes>
