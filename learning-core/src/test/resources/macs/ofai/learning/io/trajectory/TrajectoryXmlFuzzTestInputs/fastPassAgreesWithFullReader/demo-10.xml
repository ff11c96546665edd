<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Channel B</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0.4996</Data></Datum>
    <Datum><Time>100</Time><Data>0.5008</Data></Datum>
    <Datum><Time>200</Time><Data>0.5008</Data></Datum>
    <Datum><Time>300</Time><Data>0.4997</Data></Datum>
    <Datum><Time>400</Time><Data>0.499</Data></Datum>
    <Datum><Time>500</Time><Data>0.4997</Data></Datum>
    <Datum><Time>600</Time><Data>0.601</Data></Datum>
    <Datum><Time>700</Time><Data>0.7011</Data></Datum>
    <Datum><Time>800</Time><Data>0.7994</Data></Datum>
    <Datum><Time>900</Time><Data>0.8982</Data></Datum>
    <Datum><Time>1000</Time><Data>0.9997</Data></Datum>
    <Datum><Time>1100</Time><Data>1.102</Data></Datum>
    <Datum><Time>1200</Time><Data>1.2016</Data></Datum>
    <Datum><Time>1300</Time><Data>1.2987</Data></Datum>
    <Datum><Time>1400</Time><Data>1.3973</Data></Datum>
    <Datum><Time>1500</Time><Data>1.4999</Data></Datum>
    <Datum><Time>1600</Time><Data>1.5028</Data></Datum>
    <Datum><Time>1700</Time><Data>1.5017</Data></Datum>
    <Datum><Time>1800</Time><Data>1.4981</Data></Datum>
    <Datum><Time>1900</Time><Data>1.4972</Data></Datum>
  </DataSets>
</GenericTrajectory>
