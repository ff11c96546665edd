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
  <artifactId>esgm-bridge</artifactId>
  <name>esgm-bridge</name>
  <description>JacORB client of the perception system's ESGM: DataStructureConverter, BehaviourMonitoringModuleESGM, an ESGM simulator.</description>

  <properties>
    <jboss-rmi-api.version>1.0.6.Final</jboss-rmi-api.version>
  </properties>

  <dependencies>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-core</artifactId>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-modules</artifactId>
    </dependency>
    <!-- the TLS tests' certificates, probes and hostile payload -->
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>learning-modules</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.jacorb</groupId>
      <artifactId>jacorb</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jacorb</groupId>
      <artifactId>jacorb-omgapi</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <!-- JacORB 3.9 needs javax.rmi.CORBA, which Java 11 removed (recipes/jacorb.md). -->
    <dependency>
      <groupId>org.jboss.spec.javax.rmi</groupId>
      <artifactId>jboss-rmi-api_1.0_spec</artifactId>
      <version>${jboss-rmi-api.version}</version>
      <scope>runtime</scope>
    </dependency>
    <!-- The commands' log binding (learning-modules' simplelogger.properties: JacORB at warn, the
         project at info); the tests' own simplelogger.properties puts everything at warn. -->
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- idl/ (the repository's) compiled by JacORB's IDL compiler; nothing generated is committed. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>idlj-maven-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>generate</goal></goals>
          </execution>
        </executions>
        <configuration>
          <compiler>jacorb</compiler>
          <sourceDirectory>${project.basedir}/../idl</sourceDirectory>
          <includeDirs>
            <includeDir>${project.basedir}/../idl</includeDir>
          </includeDirs>
          <sources>
            <source>
              <includes>
                <include>esgm.idl</include>
              </includes>
              <packagePrefix>macs.ofai</packagePrefix>
              <additionalArguments>
                <additionalArgument>-notimestamps</additionalArgument>
                <!-- also generate what esgm.idl includes (value.idl), as spec annex A.2.1 does -->
                <additionalArgument>-all</additionalArgument>
              </additionalArguments>
            </source>
          </sources>
        </configuration>
        <dependencies>
          <dependency>
            <groupId>org.jacorb</groupId>
            <artifactId>jacorb-idl-compiler</artifactId>
            <version>${jacorb.version}</version>
          </dependency>
        </dependencies>
      </plugin>
      <!-- The run-time class path of the commands (README): target/esgm-bridge-*.jar plus target/lib/*. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>copy-runtime</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- the slow whole-system tests across network namespaces (MultiHostTlsIT, ReadmeAcrossHostsIT) -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <executions>
          <execution>
            <goals>
              <goal>integration-test</goal>
              <goal>verify</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
