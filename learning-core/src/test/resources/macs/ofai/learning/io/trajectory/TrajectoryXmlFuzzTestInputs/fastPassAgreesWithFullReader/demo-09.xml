<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel A</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.1002</Data></Datum>
    <Datum><Time>100</Time><Data>0.1001</Data></Datum>
    <Datum><Time>200</Time><Data>0.0999</Data></Datum>
    <Datum><Time>300</Time><Data>0.0998</Data></Datum>
    <Datum><Time>400</Time><Data>0.0998</Data></Datum>
    <Datum><Time>500</Time><Data>0.1997</Data></Datum>
    <Datum><Time>600</Time><Data>0.509</Data></Datum>
    <Datum><Time>700</Time><Data>0.7888</Data></Datum>
    <Datum><Time>800</Time><Data>1.011</Data></Datum>
    <Datum><Time>900</Time><Data>1.153</Data></Datum>
    <Datum><Time>1000</Time><Data>1.2006</Data></Datum>
    <Datum><Time>1100</Time><Data>1.15</Data></Datum>
    <Datum><Time>1200</Time><Data>1.0072</Data></Datum>
    <Datum><Time>1300</Time><Data>0.7863</Data></Datum>
    <Datum><Time>1400</Time><Data>0.5085</Data></Datum>
    <Datum><Time>1500</Time><Data>0.2001</Data></Datum>
    <Datum><Time>1600</Time><Data>0.2003</Data></Datum>
    <Datum><Time>1700</Time><Data>0.2004</Data></Datum>
    <Datum><Time>1800</Time><Data>0.2003</Data></Datum>
    <Datum><Time>1900</Time><Data>0.2</Data></Datum>
  </DataSets>
</GenericTrajectory>
