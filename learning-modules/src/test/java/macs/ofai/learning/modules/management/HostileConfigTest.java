package macs.ofai.learning.modules.management;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/**
 * Configs that are not what they claim are refused at {@code -r} with a message, never read wrong
 * or left to fail later (issue 10: {@code AdmittedPackages} could widen the filter to {@code com},
 * {@code javax}, {@code jdk} or {@code org}, and {@code java}/{@code sun} passed {@code -r} but ended
 * {@code -c} in a raw IllegalArgumentException; an ISO-8859-1 config without declaration was read
 * with replacement characters, rc 0; {@code /dev/zero} as a config exhausted the heap; Infinity,
 * 1e400, hex and Java suffixes were accepted as numbers).
 */
class HostileConfigTest {
    private static final String BODY = "  <Type>org.example.modules.ExternalModule</Type>\n  <RegistryHost>127.0.0.1</RegistryHost>\n"
            + "  <ID>External</ID>\n  <Parameters>\n    <Parameter name=\"AdmittedPackages\">%s</Parameter>\n"
            + "  </Parameters>\n</LAModule>\n";

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"java", "sun", "javax", "jdk", "com", "org", "com.sun", "com.sun.security.auth",
        "org.w3c.dom", "org.omg", "macs", "org.example.modules java"})
    void platformPackagesAreRefusedByTheReadTest(String packages) throws IOException {
        Path f = dir.resolve("admit.xml");
        Files.writeString(f, "<LAModule>\n" + BODY.formatted(packages));
        for (String mode : List.of("-r", "-c")) {
            ModuleManagerCheckTest.Run r = ModuleManagerCheckTest.run(mode, f.toString());
            assertEquals(ModuleManager.CONFIG_ERROR, r.status(), mode + ": " + r.out() + r.err());
            assertTrue(r.err().contains(f + " line 6: parameter AdmittedPackages") && r.err().contains("namespace")
                    || r.err().contains("JDK"), r.err());
            assertFalse(r.err().contains("Exception"), "a message, not an exception: " + r.err());
        }
    }

    @Test
    void anOwnPackageIsAdmitted() throws IOException {
        Path f = dir.resolve("admit.xml");
        Files.writeString(f, "<LAModule>\n" + BODY.formatted("org.example.modules"));
        assertEquals(0, ModuleManagerCheckTest.run("-c", f.toString()).status());
    }

    private static final String CONFIG = "<LAModule>\n  <Type>macs.ofai.learning.modules.PartitioningModule</Type>\n"
            + "  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>Partitionnér</ID>\n  <Parameters>\n"
            + "    <Parameter name=\"Part\">POST</Parameter>\n"
            + "    <Parameter name=\"Partitioner\">macs.ofai.learning.partitioning.GraphPartitioner</Parameter>\n"
            + "  </Parameters>\n</LAModule>\n";

    @Test
    void theDeclaredEncodingIsReadAndUndeclaredLatin1IsAnErrorNamingTheLine() throws Exception {
        Path f = dir.resolve("latin.xml");
        Files.write(f, ("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + CONFIG).getBytes(Charset.forName("ISO-8859-1")));
        assertEquals("Partitionnér", ModuleConfigReader.read(f).id());
        Files.write(f, CONFIG.getBytes(Charset.forName("ISO-8859-1")));
        ModuleConfigException e = assertThrows(ModuleConfigException.class, () -> ModuleConfigReader.read(f));
        assertTrue(e.getMessage().startsWith(f + " line 4: ") && e.getMessage().contains("not valid UTF-8"), e.getMessage());
        ModuleManagerCheckTest.Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status(), r.out());
        assertFalse(r.out().contains("\ufffd") || r.err().contains("\ufffd"), "no replacement characters");
        Files.write(f, ("<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n" + CONFIG).getBytes(StandardCharsets.UTF_16));
        assertEquals("Partitionnér", ModuleConfigReader.read(f).id());
    }

    @Test
    void anEndlessOrHugeFileIsRefusedBySize() throws Exception {
        Path zero = Path.of("/dev/zero");
        if (Files.isReadable(zero)) {
            ModuleConfigException e = assertThrows(ModuleConfigException.class, () -> ModuleConfigReader.read(zero));
            assertTrue(e.getMessage().contains("larger than " + ModuleConfigReader.MAX_BYTES), e.getMessage());
        }
        Path big = dir.resolve("comment.xml");
        try (OutputStream out = Files.newOutputStream(big)) {
            out.write("<LAModule><!--".getBytes(StandardCharsets.US_ASCII));
            byte[] block = "x".repeat(1 << 16).getBytes(StandardCharsets.US_ASCII);
            for (int i = 0; i < 64; i++) {
                out.write(block);
            }
            out.write("--></LAModule>".getBytes(StandardCharsets.US_ASCII));
        }
        ModuleConfigException e = assertThrows(ModuleConfigException.class, () -> ModuleConfigReader.read(big));
        assertTrue(e.getMessage().startsWith(big + ": is larger than"), e.getMessage());
    }

    private static final macs.ofai.learning.parameters.Parameter<Double> DOUBLE = macs.ofai.learning.parameters.Parameter.decimal("X");
    private static final macs.ofai.learning.parameters.Parameter<Integer> INT = macs.ofai.learning.parameters.Parameter.integer("X");
    private static final macs.ofai.learning.parameters.Parameter<Long> LONG = macs.ofai.learning.parameters.Parameter.longInteger("X");

    @ParameterizedTest
    @ValueSource(strings = {"Infinity", "-Infinity", "NaN", "1e400", "0x1p3", "1d", "2f", "٣", "３", "1_0", "+-1"})
    void numbersThatAreNotPlainDecimalsAreRefusedNamingTheParameter(String value) {
        ParameterProvider p = ParameterProvider.of(Map.of("X", value), "M");
        ParameterException e = assertThrows(ParameterException.class, () -> DOUBLE.get(p));
        assertTrue(e.getMessage().startsWith("module M: parameter X: '" + value + "' is not"), e.getMessage());
        assertEquals("X", e.getParameter());
        assertThrows(ParameterException.class, () -> INT.get(p));
        assertThrows(ParameterException.class, () -> LONG.get(p));
    }

    @Test
    void plainNumbersStillRead() {
        assertEquals(2.5e-3, macs.ofai.learning.parameters.Parameter.decimal("D")
                .get(ParameterProvider.of(Map.of("D", " 2.5e-3 "), "M")));
        assertEquals(-42, macs.ofai.learning.parameters.Parameter.integer("I").get(ParameterProvider.of(Map.of("I", "-42"), "M")));
        assertEquals(9_000_000_000L, macs.ofai.learning.parameters.Parameter.longInteger("L")
                .get(ParameterProvider.of(Map.of("L", "+9000000000"), "M")));
        assertThrows(ParameterException.class, () -> INT.get(ParameterProvider.of(Map.of("X", "9000000000"), "M")));
    }

    /**
     * A parser error inside {@code <Parameters>} names the parameter it is in or after, one outside
     * does not (issue 26: told by where the parser is, not by matching its message).
     */
    @Test
    void aParserErrorAmongTheParametersNamesTheParameter() throws IOException {
        Path f = dir.resolve("misspelt.xml");
        Files.writeString(f, "<?xml version=\"1.0\"?>\n<!DOCTYPE LAModule SYSTEM \"moduleConfig.dtd\">\n<LAModule>\n"
                + "  <Type>macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased</Type>\n"
                + "  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>P</ID>\n  <Parameters>\n"
                + "    <Parameter name=\"Threshold\">5</Parameter>\n"
                + "    <Partameter name=\"UpdateInterval\">2</Partameter>\n  </Parameters>\n</LAModule>\n");
        ModuleManagerCheckTest.Run r = ModuleManagerCheckTest.run("-r", f.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, r.status(), r.out() + r.err());
        assertTrue(r.err().contains("line 9") && r.err().contains("Partameter") && r.err().contains("(parameter "), r.err());
        Path g = dir.resolve("outside.xml");
        Files.writeString(g, "<?xml version=\"1.0\"?>\n<!DOCTYPE LAModule SYSTEM \"moduleConfig.dtd\">\n<LAModule>\n"
                + "  <Type>macs.ofai.learning.modules.learningcontrol.PartitioningControlModuleCounterBased</Type>\n"
                + "  <RegistryHst>127.0.0.1</RegistryHst>\n  <ID>P</ID>\n  <Parameters>\n"
                + "    <Parameter name=\"Threshold\">5</Parameter>\n  </Parameters>\n</LAModule>\n");
        ModuleManagerCheckTest.Run o = ModuleManagerCheckTest.run("-r", g.toString());
        assertEquals(ModuleManager.CONFIG_ERROR, o.status(), o.out() + o.err());
        assertTrue(o.err().contains("RegistryHst") && !o.err().contains("(parameter "), o.err());
    }
}
