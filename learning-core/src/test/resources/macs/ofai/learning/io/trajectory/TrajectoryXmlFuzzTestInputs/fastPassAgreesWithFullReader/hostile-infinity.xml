<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory SYSTEM "GenericTrajectory.dtd">
<GenericTrajectory>
  <Id>c</Id>
  <Type>java.lang.Double</Type>
  <BeginOfActionApplication>0</BeginOfActionApplication>
  <EndOfActionApplication>0</EndOfActionApplication>
  <DataSets>
    <Datum><Time>1</Time><Data>1e400</Data></Datum>
    <Datum><Time>2</Time><Data>0x1p3</Data></Datum>
  </DataSets>
</GenericTrajectory>
