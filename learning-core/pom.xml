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
  <artifactId>learning-core</artifactId>
  <name>learning-core</name>
  <description>Data, storage, comparison, clustering, partitioning, channel extraction and
    event characterisation of the MACS learning architecture. Plain Java, no dependencies.</description>

  <dependencies>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The project's own copies of the DTDs travel inside the jar: readers validate against them
           and never fetch anything. -->
      <resource>
        <directory>${project.basedir}/../dtd</directory>
        <targetPath>macs/ofai/learning/dtd</targetPath>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <!-- The launchers run everything on the class path; so do the tests (the module
             descriptor itself is checked by ModuleDescriptorTest, in a layer of its own). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <useModulePath>false</useModulePath>
        </configuration>
      </plugin>
      <plugin>
        <!-- Tests are compiled into the module (patched); they also use the JDK's HTTP server and
             its management beans (allocation counters). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <executions>
          <execution>
            <id>default-testCompile</id>
            <configuration>
              <compilerArgs combine.children="append">
                <arg>--add-modules=jdk.httpserver,jdk.management</arg>
                <arg>--add-reads=macs.learning.core=jdk.httpserver,java.management,jdk.management</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
