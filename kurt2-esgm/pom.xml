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
  <artifactId>kurt2-esgm</artifactId>
  <name>kurt2-esgm</name>
  <description>The robot's ESGM: the Kurt2 driver's sensor streams and the behaviour state served over CORBA, the simulated robot exploring its world.</description>

  <dependencies>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>kurt2-jni</artifactId>
    </dependency>
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>esgm-bridge</artifactId>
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
    <!-- RequiredTools and QemuGuest, kurt2-jni's test helpers -->
    <dependency>
      <groupId>macs.ofai</groupId>
      <artifactId>kurt2-jni</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <!-- the guest runs its tests with the console launcher -->
    <dependency>
      <groupId>org.junit.platform</groupId>
      <artifactId>junit-platform-console-standalone</artifactId>
      <version>1.14.5</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- The run-time class path of the commands (README): target/kurt2-esgm-*.jar plus target/lib/*. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <!-- GuestLearningIT runs the guest tests with this class path under the console launcher. -->
            <id>guest-classpath</id>
            <phase>process-test-classes</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <includeScope>test</includeScope>
              <outputFile>${project.build.directory}/test-classpath.txt</outputFile>
            </configuration>
          </execution>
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
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- the shim and jSerialComm load native code where a test reaches them -->
          <argLine>--enable-native-access=ALL-UNNAMED -Xmx2g</argLine>
          <excludes>
            <!-- guest-side tests need the kernel's CAN: GuestLearningIT runs them in qemu -->
            <exclude>**/guest/**</exclude>
          </excludes>
        </configuration>
      </plugin>
      <!-- Kurt2DeploymentIT: bin/architecture with the kurt2-sim deployment, each module its own JVM;
           GuestLearningIT: the robot's learning loop over vcan0 in the qemu guest. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <argLine>--enable-native-access=ALL-UNNAMED</argLine>
          <excludes>
            <exclude>**/guest/**</exclude>
          </excludes>
          <systemPropertyVariables>
            <kurt2.guest.cache>/var/cache/kurt2-jni-guest</kurt2.guest.cache>
            <kurt2.build>${project.build.directory}</kurt2.build>
            <macs.root>${macs.root}</macs.root>
            <java.rmi.server.hostname>127.0.0.1</java.rmi.server.hostname>
          </systemPropertyVariables>
          <trimStackTrace>false</trimStackTrace>
        </configuration>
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
