<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>macs.ofai</groupId>
    <artifactId>macs-learning</artifactId>
    <version>2.0.0-SNAPSHOT</version>
  </parent>
  <artifactId>kurt2-jni</artifactId>
  <name>kurt2-jni</name>
  <description>The Kurt2 base over Linux SocketCAN through a C JNI shim; serial devices through jSerialComm.</description>

  <dependencies>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-core</artifactId>
    </dependency>
  </dependencies>
</project>
