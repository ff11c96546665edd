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

  <properties>
    <!-- The JUnit Platform version that goes with junit.version 5.14.5 (the guest runs the console launcher). -->
    <junit.platform.version>1.14.5</junit.platform.version>
    <native.dir>${project.build.outputDirectory}/native/linux-x86_64</native.dir>
    <jni.include>${project.build.directory}/native/include</jni.include>
    <!-- The qemu guest's kernel cache (ci/setup.sh fills it; the guest test fills it lazily). -->
    <kurt2.guest.cache>/var/cache/kurt2-jni-guest</kurt2.guest.cache>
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
      <groupId>com.fazecast</groupId>
      <artifactId>jSerialComm</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <!-- The commands' log binding (Kurt2Drive, Kurt2Simulator): info and above to stderr. -->
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.platform</groupId>
      <artifactId>junit-platform-console-standalone</artifactId>
      <version>${junit.platform.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <!-- JNI headers for the C shim, as javac -h writes them. -->
          <compilerArgs combine.children="append">
            <arg>-h</arg>
            <arg>${jni.include}</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <executions>
          <execution>
            <!-- The shim, with Debian's gcc, into the jar's resources (NativeLibrary loads it from there);
                 without gcc a warning, and the tests that need the shim skip (src/main/c/build.sh). -->
            <id>build-shim</id>
            <phase>process-classes</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>bash</executable>
              <arguments>
                <argument>${project.basedir}/src/main/c/build.sh</argument>
                <argument>shim</argument>
                <argument>${native.dir}</argument>
                <argument>${jni.include}</argument>
                <argument>${java.home}</argument>
              </arguments>
            </configuration>
          </execution>
          <execution>
            <!-- The C peer of the throughput benchmark (run in the qemu guest). -->
            <id>build-c-bench</id>
            <phase>process-test-classes</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>bash</executable>
              <arguments>
                <argument>${project.basedir}/src/main/c/build.sh</argument>
                <argument>bench</argument>
                <argument>${project.build.directory}/native-test</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <!-- For the commands (README): java -cp target/kurt2-jni-*.jar:$(cat target/runtime-classpath.txt) ... -->
            <id>runtime-classpath</id>
            <phase>process-classes</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputFile>${project.build.directory}/runtime-classpath.txt</outputFile>
            </configuration>
          </execution>
          <execution>
            <!-- The guest test runs the test classes with this class path under the console launcher. -->
            <id>guest-classpath</id>
            <phase>process-test-classes</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <includeScope>test</includeScope>
              <outputFile>${project.build.directory}/test-classpath.txt</outputFile>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- The test helpers (RequiredTools, QemuGuest) for kurt2-esgm's tests. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- The shim and jSerialComm load native code: say so, instead of JDK 22+'s warnings. -->
          <argLine>--enable-native-access=ALL-UNNAMED</argLine>
          <excludes>
            <!-- Guest-side tests need the kernel's CAN: GuestSocketCanIT runs them in qemu. -->
            <exclude>**/guest/**</exclude>
          </excludes>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <argLine>--enable-native-access=ALL-UNNAMED</argLine>
          <excludes>
            <exclude>**/guest/**</exclude>
          </excludes>
          <systemPropertyVariables>
            <kurt2.guest.cache>${kurt2.guest.cache}</kurt2.guest.cache>
            <kurt2.basedir>${project.basedir}</kurt2.basedir>
            <kurt2.build>${project.build.directory}</kurt2.build>
            <kurt2.jar>${project.build.directory}/${project.build.finalName}.jar</kurt2.jar>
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
