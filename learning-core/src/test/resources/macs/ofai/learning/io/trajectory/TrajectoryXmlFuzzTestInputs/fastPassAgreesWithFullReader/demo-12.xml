<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Action A</Id>
  <Type>macs.ofai.learning.data.types.Action</Type>
  <BeginOfActionApplication>500</BeginOfActionApplication>
  <EndOfActionApplication>1500</EndOfActionApplication>
  <DataSets>
    <Datum><Time>0</Time><Data>idle</Data></Datum>
    <Datum><Time>100</Time><Data>idle</Data></Datum>
    <Datum><Time>200</Time><Data>idle</Data></Datum>
    <Datum><Time>300</Time><Data>idle</Data></Datum>
    <Datum><Time>400</Time><Data>idle</Data></Datum>
    <Datum><Time>500</Time><Data>Action A</Data></Datum>
    <Datum><Time>600</Time><Data>Action A</Data></Datum>
    <Datum><Time>700</Time><Data>Action A</Data></Datum>
    <Datum><Time>800</Time><Data>Action A</Data></Datum>
    <Datum><Time>900</Time><Data>Action A</Data></Datum>
    <Datum><Time>1000</Time><Data>Action A</Data></Datum>
    <Datum><Time>1100</Time><Data>Action A</Data></Datum>
    <Datum><Time>1200</Time><Data>Action A</Data></Datum>
    <Datum><Time>1300</Time><Data>Action A</Data></Datum>
    <Datum><Time>1400</Time><Data>Action A</Data></Datum>
    <Datum><Time>1500</Time><Data>Action A</Data></Datum>
    <Datum><Time>1600</Time><Data>idle</Data></Datum>
    <Datum><Time>1700</Time><Data>idle</Data></Datum>
    <Datum><Time>1800</Time><Data>idle</Data></Datum>
    <Datum><Time>1900</Time><Data>idle</Data></Datum>
  </DataSets>
</GenericTrajectory>
