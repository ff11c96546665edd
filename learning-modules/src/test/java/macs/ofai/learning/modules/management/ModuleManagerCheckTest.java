package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.params.provider.ValueSource;

import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.io.applicationSpacesModule.ApplicationSpacesModuleFileWriter;
import macs.ofai.learning.modules.it.Workspace;

/**
 * {@code ModuleManager -r} and {@code -c} (spec 3.2) on every file of config/ (they succeed) and on
 * broken ones (they fail with status 1 and a message naming the file, the line and the parameter).
 */
class ModuleManagerCheckTest {

    @TempDir
    static Path dir;

    @BeforeAll
    static void workspace() throws IOException {
        Workspace.create(dir);
        // ApplicationSpacesModuleLearned.xml continues a module that ApplicationSpacesModuleEmpty.xml began
        new ApplicationSpacesModuleFileWriter().write(new ApplicationSpacesModule("learned"),
                dir.resolve("var/applicationSpacesModules/learned"));
    }

    record Run(int status, String out, String err) {
    }

    static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = ModuleManager.run(args, new ByteArrayInputStream(new byte[0]),
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    static Stream<String> configFiles() throws IOException {
        try (Stream<Path> s = Files.list(Workspace.root().resolve("config"))) {
            List<String> names = s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".xml"))
                    .filter(n -> !n.startsWith("BehaviourMonitoringModuleESGM")) // esgm-bridge's, tested there
                    .sorted().toList();
            assertTrue(names.size() >= 12, "config/ holds a file for every module: " + names);
            return names.stream();
        }
    }

    @ParameterizedTest
    @MethodSource("configFiles")
    void readTestSucceedsOnEveryConfigFile(String name) {
        Run r = run("-r", Workspace.config(dir, name).toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("OK (read test)"), r.out());
    }

    @ParameterizedTest
    @MethodSource("configFiles")
    void createTestSucceedsOnEveryConfigFile(String name) {
        Run r = run("-c", Workspace.config(dir, name).toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("OK (create test)"), r.out());
    }

    @Test
    void createTestOfAnApplicationSpacesModuleWritesNothing() {
        Path learned = dir.resolve("var/applicationSpacesModules/learned");
        Run r = run("-c", Workspace.config(dir, "ApplicationSpacesModuleEmpty.xml").toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(Files.notExists(learned.resolveSibling("learned.open")));
        Run demo = run("-c", Workspace.config(dir, "ApplicationSpacesModule.xml").toString());
        assertEquals(0, demo.status(), demo.err());
        assertTrue(Files.notExists(dir.resolve("demo/applicationSpacesModules/demo_new")));
    }

    private static final String HEAD = "<?xml version=\"1.0\"?>\n<LAModule>\n";

    /** A broken file, the line and the words its message must contain. */
    record Broken(String name, String text, String... expected) {
        @Override
        public String toString() {
            return name;
        }
    }

    static Stream<Broken> brokenFiles() {
        return Stream.of(
                new Broken("malformed.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">POST</Parametr>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 7", "Part"),
                // the spec's own example of 3.3.2, verbatim: elements out of the DTD's order and the
                // "Partameter" element closed by </Parameter>
                new Broken("spec-partameter.xml", "<?xml version=\"1.0\"?>\n<LAModule>\n"
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">\n      POST\n    </Parameter>\n"
                        + "    <Partameter name=\"Partitioner\">\n"
                        + "\n\n        macs.ofai.learning.partitioning.GraphPartitioner\n"
                        + "    </Parameter>\n</Parameters>\n</LAModule>\n", "line 14", "Partameter", "Partitioner"),
                new Broken("partameter-only.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">POST</Parameter>\n"
                        + "    <Partameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Partameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 8", "Partameter", "Partitioner"),
                new Broken("unknown-type.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.NoSuchModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>X</ID>\n  <Parameters/>\n</LAModule>\n", "line 3", "Type", "unknown class"),
                new Broken("foreign-type.xml", HEAD
                        + "  <Type>javax.management.remote.rmi.RMIServerImpl</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>X</ID>\n  <Parameters/>\n</LAModule>\n", "line 3", "Type", "outside the project"),
                new Broken("not-a-module.xml", HEAD
                        + "  <Type>macs.ofai.tools.ParameterProvider</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>X</ID>\n  <Parameters/>\n</LAModule>\n", "line 3", "Type", "java.rmi.Remote"),
                new Broken("missing-parameter.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 6", "parameter Part is missing"),
                new Broken("mistyped-parameter.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>PartitioningControlModule</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Threshold\">four</Parameter>\n"
                        + "    <Parameter name=\"UpdateInterval\">10</Parameter>\n"
                        + "    <Parameter name=\"ApplicationSpacesModuleInterface\">//127.0.0.1/ApplicationSpacesModule</Parameter>\n"
                        + "    <Parameter name=\"PartitioningModuleInterface\">//127.0.0.1/GraphPartitioner</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 7", "parameter Threshold", "'four' is not an integer"),
                new Broken("bad-part.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">AFTER</Parameter>\n"
                        + "    <Parameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 7", "parameter Part", "AFTER"),
                new Broken("unknown-parameter.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">POST</Parameter>\n"
                        + "    <Parameter name=\"Partitoner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 8", "Partitoner", "unknown parameter"),
                new Broken("partitioner-outside.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">POST</Parameter>\n"
                        + "    <Parameter name=\"Partitioner\">java.lang.Object</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 8", "parameter Partitioner", "outside"),
                new Broken("bad-url.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.learningcontrol.DataSupplyControl</Type>\n"
                        + "  <RegistryHost>127.0.0.1</RegistryHost>\n"
                        + "  <ID>DataSupplyControlModule</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"UpdateInterval\">1</Parameter>\n"
                        + "    <Parameter name=\"ApplicationSpacesModuleInterface\">127.0.0.1/ApplicationSpacesModule</Parameter>\n"
                        + "    <Parameter name=\"AffordanceRepresentationRepositoryInterface\">//127.0.0.1/R</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 8", "ApplicationSpacesModuleInterface", "module URL"),
                new Broken("unknown-host.xml", HEAD
                        + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                        + "  <RegistryHost>registry.invalid</RegistryHost>\n"
                        + "  <ID>GraphPartitioner</ID>\n"
                        + "  <Parameters>\n"
                        + "    <Parameter name=\"Part\">POST</Parameter>\n"
                        + "    <Parameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                        + "  </Parameters>\n</LAModule>\n", "line 4", "RegistryHost", "registry.invalid"),
                new Broken("entity.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE LAModule [ <!ENTITY x SYSTEM \"file:///etc/passwd\"> ]>\n"
                        + "<LAModule>\n  <Type>&x;</Type>\n  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>X</ID>\n"
                        + "  <Parameters/>\n</LAModule>\n", "line 2", "entit"));
    }

    @ParameterizedTest
    @MethodSource("brokenFiles")
    void readAndCreateTestsFailOnBrokenFiles(Broken b) throws IOException {
        Path f = dir.resolve("broken").resolve(b.name());
        Files.createDirectories(f.getParent());
        Files.writeString(f, b.text());
        for (String mode : new String[] {"-r", "-c"}) {
            Run r = run(mode, f.toString());
            assertEquals(ModuleManager.CONFIG_ERROR, r.status(), mode + " " + b.name() + ": " + r.out() + r.err());
            assertTrue(r.err().contains(f.toString()), mode + " names the file: " + r.err());
            for (String e : b.expected()) {
                assertTrue(r.err().contains(e), mode + " " + b.name() + " says '" + e + "': " + r.err());
            }
        }
    }

    @Test
    void theSpecsCounterBasedExampleReadsWithItsTypeBrokenOverLines() throws IOException {
        // spec 3.3.3's example as the spec means it (its note: the line break in Type is layout only)
        Path f = dir.resolve("spec-3.3.3.xml");
        Files.writeString(f, "<?xml version=\"1.0\"?>\n<LAModule>\n  <Type>\n    macs.ofai.learning.modules.learningcontrol.\n"
                + "    PartitioningControlModuleCounterBased\n  </Type>\n  <RegistryHost>127.0.0.1</RegistryHost>\n"
                + "  <ID>PartitioningControlModule</ID>\n  <Parameters>\n    <Parameter name=\"Threshold\">4</Parameter>\n"
                + "    <Parameter name=\"UpdateInterval\">10</Parameter>\n"
                + "    <Parameter name=\"ApplicationSpacesModuleInterface\">\n      //127.0.0.1/ApplicationSpacesModule\n"
                + "    </Parameter>\n    <Parameter name=\"PartitioningModuleInterface\">\n        //127.0.0.1/GraphPartitioner\n"
                + "    </Parameter>\n</Parameters>\n</LAModule>\n");
        Run r = run("-r", f.toString());
        assertEquals(0, r.status(), r.err());
        assertTrue(r.out().contains("PartitioningControlModuleCounterBased 'PartitioningControlModule'"), r.out());
    }

    @Test
    void aTypeOutsideTheProjectNeedsAdmittedPackages() throws IOException {
        String body = "  <Type>org.example.modules.ExternalModule</Type>\n  <RegistryHost>127.0.0.1</RegistryHost>\n"
                + "  <ID>External</ID>\n  <Parameters>\n%s  </Parameters>\n</LAModule>\n";
        Path refused = dir.resolve("external-refused.xml");
        Files.writeString(refused, HEAD + body.formatted(""));
        Run r = run("-c", refused.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status(), r.out());
        assertTrue(r.err().contains("line 3: Type org.example.modules.ExternalModule: outside"), r.err());
        Path admitted = dir.resolve("external-admitted.xml");
        Files.writeString(admitted, HEAD + body.formatted(
                "    <Parameter name=\"AdmittedPackages\">org.example.modules</Parameter>\n"));
        Run ok = run("-c", admitted.toString());
        assertEquals(0, ok.status(), ok.err());
        Path jdk = dir.resolve("external-jdk.xml");
        Files.writeString(jdk, HEAD + body.formatted("    <Parameter name=\"AdmittedPackages\">java.util</Parameter>\n"));
        Run bad = run("-r", jdk.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, bad.status(), bad.out());
        assertTrue(bad.err().contains("parameter AdmittedPackages"), bad.err());
    }

    @Test
    void createTestFailsWhereNoRegistryCanBeReached() throws IOException {
        Path f = dir.resolve("broken/remote-host.xml");
        Files.createDirectories(f.getParent());
        // 192.0.2.1 (TEST-NET-1) is never this machine and never answers; plain RMI (the opt-out of
        // a closed lab network), so that the registry is looked for rather than TLS settings asked for
        Files.writeString(f, HEAD + "  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
                + "  <RegistryHost>192.0.2.1</RegistryHost>\n  <ID>GraphPartitioner</ID>\n  <Parameters>\n"
                + "    <Parameter name=\"Part\">POST</Parameter>\n"
                + "    <Parameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
                + "    <Parameter name=\"PlainRmiOnNetwork\">true</Parameter>\n"
                + "  </Parameters>\n</LAModule>\n");
        Run r = run("-c", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status(), r.out() + r.err());
        assertTrue(r.err().contains(f + " line 4: RegistryHost 192.0.2.1"), r.err());
        assertTrue(r.err().contains("no RMI registry answers"), r.err());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "-x", "-r"})
    void wrongUsageExitsWithTwo(String arg) {
        Run r = arg.isEmpty() ? run() : run(arg);
        assertEquals(ModuleManager.USAGE, r.status());
        assertTrue(r.err().contains("usage: ModuleManager [-r|-c] <config.xml>"), r.err());
    }

    @Test
    void missingFileIsNamed() {
        Run r = run("-r", dir.resolve("nowhere.xml").toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status());
        assertTrue(r.err().contains("nowhere.xml: no such config file"), r.err());
    }
}
