<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>c</Id>
  <Type>macs.ofai.learning.data.types.ColorBlob</Type>
  <BeginOfActionApplication>0</BeginOfActionApplication>
  <EndOfActionApplication>0</EndOfActionApplication>
  <DataSets>
    <Datum><Time>1</Time><Data>x=1 y=2 size=3 rgb=ff0000</Data></Datum>
    <Datum><Time>2</Time><Data>x=1.5 y=-2 size=0 rgb=00ff00</Data></Datum>
  </DataSets>
</GenericTrajectory>
