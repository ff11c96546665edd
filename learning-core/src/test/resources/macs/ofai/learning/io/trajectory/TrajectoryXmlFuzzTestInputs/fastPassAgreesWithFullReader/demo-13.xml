<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel A</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.1</Data></Datum>
    <Datum><Time>100</Time><Data>0.0999</Data></Datum>
    <Datum><Time>200</Time><Data>0.0998</Data></Datum>
    <Datum><Time>300</Time><Data>0.0998</Data></Datum>
    <Datum><Time>400</Time><Data>0.0999</Data></Datum>
    <Datum><Time>500</Time><Data>0.2001</Data></Datum>
    <Datum><Time>600</Time><Data>0.5099</Data></Datum>
    <Datum><Time>700</Time><Data>0.7893</Data></Datum>
    <Datum><Time>800</Time><Data>1.0103</Data></Datum>
    <Datum><Time>900</Time><Data>1.151</Data></Datum>
    <Datum><Time>1000</Time><Data>1.1984</Data></Datum>
    <Datum><Time>1100</Time><Data>1.1488</Data></Datum>
    <Datum><Time>1200</Time><Data>1.0074</Data></Datum>
    <Datum><Time>1300</Time><Data>0.7874</Data></Datum>
    <Datum><Time>1400</Time><Data>0.5095</Data></Datum>
    <Datum><Time>1500</Time><Data>0.2004</Data></Datum>
    <Datum><Time>1600</Time><Data>0.2004</Data></Datum>
    <Datum><Time>1700</Time><Data>0.2002</Data></Datum>
    <Datum><Time>1800</Time><Data>0.1999</Data></Datum>
    <Datum><Time>1900</Time><Data>0.1997</Data></Datum>
  </DataSets>
</GenericTrajectory>
