<?xml version="1.0" encoding="UTF-8"?>
<!-- highway3: closed one-way ring, circumference 500.0 m, radius 500/(2*pi) = 79.5775 m, centre (200, 200).
     Counter-clockwise; source for tools/make-network.sh. -->
<!-- Each node has a custom shape: a radial line across the road, so netconvert cuts the edges exactly at
     the node and consecutive lanes meet without a geometric gap. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n0" x="279.5775" y="200.0000" type="priority" shape="272.5775,200.0000 286.5775,200.0000"/>
    <node id="n1" x="200.0000" y="279.5775" type="priority" shape="200.0000,272.5775 200.0000,286.5775"/>
    <node id="n2" x="120.4225" y="200.0000" type="priority" shape="127.4225,200.0000 113.4225,200.0000"/>
    <node id="n3" x="200.0000" y="120.4225" type="priority" shape="200.0000,127.4225 200.0000,113.4225"/>
</nodes>
