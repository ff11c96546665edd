<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel A</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.2003</Data></Datum>
    <Datum><Time>100</Time><Data>0.2004</Data></Datum>
    <Datum><Time>200</Time><Data>0.2003</Data></Datum>
    <Datum><Time>300</Time><Data>0.2</Data></Datum>
    <Datum><Time>400</Time><Data>0.1997</Data></Datum>
    <Datum><Time>500</Time><Data>0.3992</Data></Datum>
    <Datum><Time>600</Time><Data>1.0163</Data></Datum>
    <Datum><Time>700</Time><Data>1.5747</Data></Datum>
    <Datum><Time>800</Time><Data>2.0198</Data></Datum>
    <Datum><Time>900</Time><Data>2.3063</Data></Datum>
    <Datum><Time>1000</Time><Data>2.4046</Data></Datum>
    <Datum><Time>1100</Time><Data>2.3045</Data></Datum>
    <Datum><Time>1200</Time><Data>2.0173</Data></Datum>
    <Datum><Time>1300</Time><Data>1.5731</Data></Datum>
    <Datum><Time>1400</Time><Data>1.016</Data></Datum>
    <Datum><Time>1500</Time><Data>0.3994</Data></Datum>
    <Datum><Time>1600</Time><Data>0.3999</Data></Datum>
    <Datum><Time>1700</Time><Data>0.4005</Data></Datum>
    <Datum><Time>1800</Time><Data>0.4008</Data></Datum>
    <Datum><Time>1900</Time><Data>0.4007</Data></Datum>
  </DataSets>
</GenericTrajectory>
