<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE GenericTrajectory [<!ENTITY x "xx">]>
<GenericTrajectory><Id>&x;</Id></GenericTrajectory>