<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel B</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.499</Data></Datum>
    <Datum><Time>100</Time><Data>0.4999</Data></Datum>
    <Datum><Time>200</Time><Data>0.5009</Data></Datum>
    <Datum><Time>300</Time><Data>0.5007</Data></Datum>
    <Datum><Time>400</Time><Data>0.4995</Data></Datum>
    <Datum><Time>500</Time><Data>1.4971</Data></Datum>
    <Datum><Time>600</Time><Data>1.4</Data></Datum>
    <Datum><Time>700</Time><Data>1.3025</Data></Datum>
    <Datum><Time>800</Time><Data>1.2013</Data></Datum>
    <Datum><Time>900</Time><Data>1.0986</Data></Datum>
    <Datum><Time>1000</Time><Data>0.9982</Data></Datum>
    <Datum><Time>1100</Time><Data>0.9002</Data></Datum>
    <Datum><Time>1200</Time><Data>0.8016</Data></Datum>
    <Datum><Time>1300</Time><Data>0.7006</Data></Datum>
    <Datum><Time>1400</Time><Data>0.5991</Data></Datum>
    <Datum><Time>1500</Time><Data>0.4991</Data></Datum>
    <Datum><Time>1600</Time><Data>0.5002</Data></Datum>
    <Datum><Time>1700</Time><Data>0.501</Data></Datum>
    <Datum><Time>1800</Time><Data>0.5003</Data></Datum>
    <Datum><Time>1900</Time><Data>0.4992</Data></Datum>
  </DataSets>
</GenericTrajectory>
