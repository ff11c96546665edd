<?xml version="1.0" encoding="UTF-8"?>
<EventCharacteriser class="macs.ofai.learning.characterisation.PrototypeEventCharacteriser">
  <Resolution>8</Resolution>
  <Notes/>
  <Provenance>
    <ApplicationSpace>Action A</ApplicationSpace>
    <PartitionerName>GraphPartitioner</PartitionerName>
    <PartitionerClass>macs.ofai.learning.partitioning.GraphPartitioner</PartitionerClass>
    <Part>POST</Part>
    <ChannelExtractorName>Outcome</ChannelExtractorName>
    <ChannelExtractorClass>macs.ofai.learning.channelExtraction.GraphChannelExtractor</ChannelExtractorClass>
    <ChannelExtractorType>OUTCOME</ChannelExtractorType>
    <NumberOfPartitions>2</NumberOfPartitions>
    <NumberOfSets>4</NumberOfSets>
  </Provenance>
  <Prototypes>
    <NumericPrototype partition="0" channel="Channel A" part="PRE" type="java.lang.Double" n="2">
      <Component name="value">
        <Mean>0.25015 0.2502928571428571 0.25040714285714283 0.25043571428571426 0.25039285714285714 0.2502785714285714 0.25012142857142855 0.24995</Mean>
        <Spread>0.04984999999999999 0.04993571428571428 0.05002142857142858 0.050107142857142836 0.050178571428571406 0.05023571428571426 0.05025 0.05025000000000002</Spread>
      </Component>
    </NumericPrototype>
    <NumericPrototype partition="0" channel="Channel A" part="POST" type="java.lang.Double" n="2">
      <Component name="value">
        <Mean>0.49935 1.96675 2.8803 2.8823 1.9685000000000001 0.4991 0.50005 0.50085</Mean>
        <Spread>0.10015000000000002 0.39205 0.5740000000000001 0.5778000000000001 0.3954000000000001 0.09970000000000001 0.09955 0.10014999999999999</Spread>
      </Component>
    </NumericPrototype>
    <CategoricalPrototype partition="0" channel="Index Channel" part="PRE" type="macs.ofai.learning.data.types.Index" n="2">
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
    </CategoricalPrototype>
    <CategoricalPrototype partition="0" channel="Index Channel" part="POST" type="macs.ofai.learning.data.types.Index" n="2">
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>4</Mode>
        <Frequency>1.0</Frequency>
      </Point>
    </CategoricalPrototype>
    <NumericPrototype partition="1" channel="Channel A" part="PRE" type="java.lang.Double" n="2">
      <Component name="value">
        <Mean>0.1001 0.10004285714285716 0.09997857142857142 0.09989285714285714 0.09983571428571428 0.09980714285714286 0.09982142857142857 0.09985</Mean>
        <Spread>9.999999999999593E-5 9.999999999999593E-5 9.285714285713759E-5 6.428571428571117E-5 3.5714285714284755E-5 7.142857142858339E-6 2.1428571428575016E-5 5.000000000000143E-5</Spread>
      </Component>
    </NumericPrototype>
    <NumericPrototype partition="1" channel="Channel A" part="POST" type="java.lang.Double" n="2">
      <Component name="value">
        <Mean>0.1999 0.78905 1.1520000000000001 1.1494 0.78685 0.20024999999999998 0.20029999999999998 0.19985</Mean>
        <Spread>2.0000000000000573E-4 2.50000000000028E-4 0.0010000000000000009 5.999999999999339E-4 5.499999999999949E-4 1.4999999999999736E-4 1.0000000000000286E-4 1.5000000000001124E-4</Spread>
      </Component>
    </NumericPrototype>
    <CategoricalPrototype partition="1" channel="Index Channel" part="PRE" type="macs.ofai.learning.data.types.Index" n="2">
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>0</Mode>
        <Frequency>1.0</Frequency>
      </Point>
    </CategoricalPrototype>
    <CategoricalPrototype partition="1" channel="Index Channel" part="POST" type="macs.ofai.learning.data.types.Index" n="2">
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
      <Point>
        <Mode>7</Mode>
        <Frequency>1.0</Frequency>
      </Point>
    </CategoricalPrototype>
  </Prototypes>
</EventCharacteriser>
