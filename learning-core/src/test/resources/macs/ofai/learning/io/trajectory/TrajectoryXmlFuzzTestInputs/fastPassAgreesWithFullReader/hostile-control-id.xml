<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>a&#0;b</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>0</BeginOfActionApplication>
  <EndOfActionApplication>0</EndOfActionApplication>
  <DataSets>
    <Datum><Time>1</Time><Data>1</Data></Datum>
  </DataSets>
</GenericTrajectory>
