<?xml version="1.0" encoding="UTF-8"?>
<Partitioner class="macs.ofai.learning.partitioning.GraphPartitioner">
  <Part>POST</Part>
  <MinimumSupport>2</MinimumSupport>
  <ActionRelatedChannels/>
  <ComparatorPackages/>
  <Thresholds/>
  <Provenance space="Action A" sets="4" created="2026-12-17T05:13:16.228446420Z"/>
  <Sets>
    <Set>ts00</Set>
    <Set>ts01</Set>
    <Set>ts02</Set>
    <Set>ts03</Set>
  </Sets>
  <Clusterers>
    <Clusterer trajectory="Action A" comparator="macs.ofai.learning.data.types.Action" threshold="0.1">0 0 0 0</Clusterer>
    <Clusterer trajectory="Channel A" comparator="java.lang.Double-Area" threshold="0.15">0 1 2 2</Clusterer>
    <Clusterer trajectory="Channel A" comparator="java.lang.Double-Correlation" threshold="0.2">0 0 0 0</Clusterer>
    <Clusterer trajectory="Channel B" comparator="java.lang.Double-Area" threshold="0.15">0 0 0 1</Clusterer>
    <Clusterer trajectory="Channel B" comparator="java.lang.Double-Correlation" threshold="0.2">0 0 0 1</Clusterer>
    <Clusterer trajectory="Index Channel" comparator="macs.ofai.learning.data.types.Index" threshold="0.1">0 0 1 1</Clusterer>
  </Clusterers>
  <DSGs>
    <DSG number="0">
      <Node trajectory="Channel A" comparator="java.lang.Double-Area">0 1</Node>
      <Node trajectory="Index Channel" comparator="macs.ofai.learning.data.types.Index">0</Node>
    </DSG>
    <DSG number="1">
      <Node trajectory="Channel A" comparator="java.lang.Double-Area">2</Node>
      <Node trajectory="Index Channel" comparator="macs.ofai.learning.data.types.Index">1</Node>
    </DSG>
  </DSGs>
</Partitioner>
