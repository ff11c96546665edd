<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel B</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.5005</Data></Datum>
    <Datum><Time>100</Time><Data>0.501</Data></Datum>
    <Datum><Time>200</Time><Data>0.5</Data></Datum>
    <Datum><Time>300</Time><Data>0.499</Data></Datum>
    <Datum><Time>400</Time><Data>0.4995</Data></Datum>
    <Datum><Time>500</Time><Data>0.5006</Data></Datum>
    <Datum><Time>600</Time><Data>0.6011</Data></Datum>
    <Datum><Time>700</Time><Data>0.6998</Data></Datum>
    <Datum><Time>800</Time><Data>0.7984</Data></Datum>
    <Datum><Time>900</Time><Data>0.8992</Data></Datum>
    <Datum><Time>1000</Time><Data>1.0015</Data></Datum>
    <Datum><Time>1100</Time><Data>1.1019</Data></Datum>
    <Datum><Time>1200</Time><Data>1.1994</Data></Datum>
    <Datum><Time>1300</Time><Data>1.2974</Data></Datum>
    <Datum><Time>1400</Time><Data>1.3991</Data></Datum>
    <Datum><Time>1500</Time><Data>1.5025</Data></Datum>
    <Datum><Time>1600</Time><Data>1.5023</Data></Datum>
    <Datum><Time>1700</Time><Data>1.4988</Data></Datum>
    <Datum><Time>1800</Time><Data>1.497</Data></Datum>
    <Datum><Time>1900</Time><Data>1.4995</Data></Datum>
  </DataSets>
</GenericTrajectory>
