<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel A</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.3</Data></Datum>
    <Datum><Time>100</Time><Data>0.3004</Data></Datum>
    <Datum><Time>200</Time><Data>0.3006</Data></Datum>
    <Datum><Time>300</Time><Data>0.3005</Data></Datum>
    <Datum><Time>400</Time><Data>0.3002</Data></Datum>
    <Datum><Time>500</Time><Data>0.5995</Data></Datum>
    <Datum><Time>600</Time><Data>1.5243</Data></Datum>
    <Datum><Time>700</Time><Data>2.3588</Data></Datum>
    <Datum><Time>800</Time><Data>3.0239</Data></Datum>
    <Datum><Time>900</Time><Data>3.4543</Data></Datum>
    <Datum><Time>1000</Time><Data>3.6056</Data></Datum>
    <Datum><Time>1100</Time><Data>3.4601</Data></Datum>
    <Datum><Time>1200</Time><Data>3.0315</Data></Datum>
    <Datum><Time>1300</Time><Data>2.3639</Data></Datum>
    <Datum><Time>1400</Time><Data>1.5253</Data></Datum>
    <Datum><Time>1500</Time><Data>0.5988</Data></Datum>
    <Datum><Time>1600</Time><Data>0.5989</Data></Datum>
    <Datum><Time>1700</Time><Data>0.5996</Data></Datum>
    <Datum><Time>1800</Time><Data>0.6004</Data></Datum>
    <Datum><Time>1900</Time><Data>0.601</Data></Datum>
  </DataSets>
</GenericTrajectory>
