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
  <artifactId>bench</artifactId>
  <name>bench</name>
  <description>JMH benchmarks of the learning architecture. Build with ./mvnw -pl bench -am package,
    run with java -jar bench/target/benchmarks.jar (see bench/README.md).</description>

  <dependencies>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-core</artifactId>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-core</artifactId>
      <type>test-jar</type>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-modules</artifactId>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>esgm-bridge</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>kurt2-jni</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <scope>provided</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <annotationProcessorPaths>
            <path>
              <groupId>org.openjdk.jmh</groupId>
              <artifactId>jmh-generator-annprocess</artifactId>
              <version>${jmh.version}</version>
            </path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>benchmarks</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.openjdk.jmh.Main</mainClass>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
