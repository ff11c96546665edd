<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Index Channel</Id>
  <Type>macs.ofai.learning.data.types.Index</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>0</Data></Datum>
    <Datum><Time>100</Time><Data>0</Data></Datum>
    <Datum><Time>200</Time><Data>0</Data></Datum>
    <Datum><Time>300</Time><Data>0</Data></Datum>
    <Datum><Time>400</Time><Data>0</Data></Datum>
    <Datum><Time>500</Time><Data>4</Data></Datum>
    <Datum><Time>600</Time><Data>4</Data></Datum>
    <Datum><Time>700</Time><Data>4</Data></Datum>
    <Datum><Time>800</Time><Data>4</Data></Datum>
    <Datum><Time>900</Time><Data>4</Data></Datum>
    <Datum><Time>1000</Time><Data>4</Data></Datum>
    <Datum><Time>1100</Time><Data>4</Data></Datum>
    <Datum><Time>1200</Time><Data>4</Data></Datum>
    <Datum><Time>1300</Time><Data>4</Data></Datum>
    <Datum><Time>1400</Time><Data>4</Data></Datum>
    <Datum><Time>1500</Time><Data>4</Data></Datum>
    <Datum><Time>1600</Time><Data>4</Data></Datum>
    <Datum><Time>1700</Time><Data>4</Data></Datum>
    <Datum><Time>1800</Time><Data>4</Data></Datum>
    <Datum><Time>1900</Time><Data>4</Data></Datum>
  </DataSets>
</GenericTrajectory>
