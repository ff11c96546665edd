<?xml version="1.0" encoding="UTF-8"?>
<ChannelExtractor class="macs.ofai.learning.channelExtraction.GraphChannelExtractor">
  <Type>CUE</Type>
  <CueMethod>PREDICTIVE</CueMethod>
  <MinimumSupport>2</MinimumSupport>
  <Thresholds/>
  <Partition number="0"/>
  <Partition number="1">
    <Channel>Channel A</Channel>
  </Partition>
</ChannelExtractor>
