<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3: closed one-way ring, circumference 1800.0 m, radius 1800/(2*pi) = 286.4789 m, centre (200, 200).
     Counter-clockwise; source for tools/make-network.sh. The circumference is calibrated (issue 18,
     docs/world.md); tools/make_ring.py 1800 writes the same geometry. -->
<!-- Each node has a custom shape: a radial line across the road, so netconvert cuts the edges exactly at
     the node and consecutive lanes meet without a geometric gap. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="486.4789" y="200.0000" type="priority" shape="479.4789,200.0000 493.4789,200.0000"/>
    <node id="n1" x="200.0000" y="486.4789" type="priority" shape="200.0000,479.4789 200.0000,493.4789"/>
    <node id="n2" x="-86.4789" y="200.0000" type="priority" shape="-79.4789,200.0000 -93.4789,200.0000"/>
    <node id="n3" x="200.0000" y="-86.4789" type="priority" shape="200.0000,-79.4789 200.0000,-93.4789"/>
</nodes>
