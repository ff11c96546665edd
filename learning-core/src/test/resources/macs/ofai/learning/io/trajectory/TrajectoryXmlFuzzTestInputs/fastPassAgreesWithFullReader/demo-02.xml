<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel B</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.501</Data></Datum>
    <Datum><Time>100</Time><Data>0.5003</Data></Datum>
    <Datum><Time>200</Time><Data>0.4992</Data></Datum>
    <Datum><Time>300</Time><Data>0.4992</Data></Datum>
    <Datum><Time>400</Time><Data>0.5004</Data></Datum>
    <Datum><Time>500</Time><Data>0.501</Data></Datum>
    <Datum><Time>600</Time><Data>0.6002</Data></Datum>
    <Datum><Time>700</Time><Data>0.6987</Data></Datum>
    <Datum><Time>800</Time><Data>0.7989</Data></Datum>
    <Datum><Time>900</Time><Data>0.9009</Data></Datum>
    <Datum><Time>1000</Time><Data>1.0019</Data></Datum>
    <Datum><Time>1100</Time><Data>1.1</Data></Datum>
    <Datum><Time>1200</Time><Data>1.1977</Data></Datum>
    <Datum><Time>1300</Time><Data>1.2985</Data></Datum>
    <Datum><Time>1400</Time><Data>1.4018</Data></Datum>
    <Datum><Time>1500</Time><Data>1.5028</Data></Datum>
    <Datum><Time>1600</Time><Data>1.4997</Data></Datum>
    <Datum><Time>1700</Time><Data>1.497</Data></Datum>
    <Datum><Time>1800</Time><Data>1.4987</Data></Datum>
    <Datum><Time>1900</Time><Data>1.5022</Data></Datum>
  </DataSets>
</GenericTrajectory>
