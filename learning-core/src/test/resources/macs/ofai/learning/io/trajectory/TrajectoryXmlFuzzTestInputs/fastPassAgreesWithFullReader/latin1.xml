<?xml version="1.0" encoding="ISO-8859-1"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>Partitionnér</Id>
  <Type>java.lang.String</Type>
  <BeginOfActionApplication>0</BeginOfActionApplication>
  <EndOfActionApplication>0</EndOfActionApplication>
  <DataSets>
    <Datum><Time>1</Time><Data>été</Data></Datum>
  </DataSets>
</GenericTrajectory>
