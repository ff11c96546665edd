<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>c</Id>
  <Type>java.lang.Long</Type>
  <BeginOfActionApplication>0</BeginOfActionApplication>
  <EndOfActionApplication>0</EndOfActionApplication>
  <DataSets>
    <Datum><Time>9223372036854775807</Time><Data>1</Data></Datum>
    <Datum><Time>5</Time><Data>٣</Data></Datum>
  </DataSets>
</GenericTrajectory>
