package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.io.xml.XmlSource;

/**
 * Crafted trajectory files end in a clear error naming file and line, never in an
 * OutOfMemoryError or a silently wrong number (issue 10: a 100 MB attribute, a 200 MB {@code <Id>},
 * a 300 MB comment exhausted a 256 MB heap; {@code Infinity}, {@code 1e400}, {@code 0x1p3},
 * {@code 1d} and non-ASCII digits were accepted as numbers).
 */
class HostileTrajectoryFilesTest {
    private static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

    private final GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();

    private static String doc(String type, String id, String data) {
        return HEAD + "<GenericTrajectory>\n"           // line 2
                + "  <Id>" + id + "</Id>\n"              // 3
                + "  <Type>" + type + "</Type>\n"        // 4
                + "  <BeginOfActionApplication>10</BeginOfActionApplication>\n" // 5
                + "  <EndOfActionApplication>30</EndOfActionApplication>\n"     // 6
                + "  <DataSets>\n"                       // 7
                + data                                   // 8...
                + "  </DataSets>\n</GenericTrajectory>\n";
    }

    private StorageException refused(Path file) {
        StorageException e = assertThrows(StorageException.class, () -> reader.readFile(file));
        assertEquals(file.toString(), e.getFile());
        assertTrue(e.getLine() > 0, e.getMessage());
        return e;
    }

    private StorageException refused(Path dir, String xml) throws IOException {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, xml);
        return refused(file);
    }

    @ParameterizedTest(name = "{0} as {1}")
    @CsvSource(delimiter = '|', value = {
        "Infinity|java.lang.Double", "-Infinity|java.lang.Double", "1e400|java.lang.Double", "-1e400|java.lang.Double",
        "0x1p3|java.lang.Double", "1d|java.lang.Double", "2f|java.lang.Double", "1.5D|java.lang.Double",
        "٣|java.lang.Double", "３|java.lang.Double", "1_000|java.lang.Double", "NaN|java.lang.Double",
        "Infinity|java.lang.Float", "1e39|java.lang.Float", "0x10|java.lang.Integer", "٣|java.lang.Integer",
        "３|java.lang.Long", "7L|java.lang.Long", "99999999999999999999|java.lang.Long", "+-1|java.lang.Integer",
        "٣|macs.ofai.learning.data.types.Index", "x=Infinity y=0 size=1 rgb=000000|macs.ofai.learning.data.types.ColorBlob",
        "x=0x1p3 y=0 scale=1 orientation=0|macs.ofai.learning.data.types.Point2dFeature",
    })
    void numbersThatAreNotPlainDecimalsAreRefused(String value, String type, @TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc(type, "c", "    <Datum><Time>20</Time><Data>" + value + "</Data></Datum>\n"));
        assertEquals(8, e.getLine(), e.getMessage());
    }

    @ParameterizedTest
    @ValueSource(strings = {"١٠", "0x10", "1e1", "1.0", "9223372036854775808", "+", ""})
    void stampsThatAreNotPlainIntegersAreRefused(String time, @TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("java.lang.Double", "c", "    <Datum><Time>" + time
                + "</Time><Data>1</Data></Datum>\n"));
        assertEquals(8, e.getLine(), e.getMessage());
    }

    @Test
    void plainDecimalsInEveryFormStillRead(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, doc("java.lang.Double", "c", "    <Datum><Time>-5</Time><Data>+1.5</Data></Datum>\n"
                + "    <Datum><Time>+7</Time><Data>-2E-3</Data></Datum>\n"
                + "    <Datum><Time>9</Time><Data>.5</Data></Datum>\n"
                + "    <Datum><Time>11</Time><Data>4.</Data></Datum>\n"
                + "    <Datum><Time>12</Time><Data>1e-400</Data></Datum>\n"));
        GenericTrajectory<?> t = reader.readFile(file);
        assertEquals(5, t.size());
        assertEquals(-0.002, t.getDouble(1));
        assertEquals(0.0, t.getDouble(4), "underflow reads as zero");
    }

    @Test
    void stampsBeyondTheRangeAreRefused(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("java.lang.Double", "c", "    <Datum><Time>"
                + (GenericTrajectory.MAX_STAMP + 1) + "</Time><Data>1</Data></Datum>\n"));
        assertTrue(e.getMessage().contains("outside the range of stamps"), e.getMessage());
        e = refused(dir, doc("java.lang.Double", "c", "").replace("<EndOfActionApplication>30<",
                "<EndOfActionApplication>" + Long.MAX_VALUE + "<"));
        assertTrue(e.getMessage().contains("outside the range of stamps"), e.getMessage());
    }

    @Test
    void poisonIdsAreRefused(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("java.lang.Double", "a&#10;b", ""));
        assertEquals(3, e.getLine());
        assertTrue(e.getMessage().contains("U+000A"), e.getMessage());
        e = refused(dir, doc("java.lang.Double", "rlo&#x202E;x", ""));
        assertTrue(e.getMessage().contains("U+202E"), e.getMessage());
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, doc("java.lang.Double", "cafe\u0301", ""));
        assertEquals("caf\u00e9", reader.readFile(file).getID(), "an NFD <Id> reads as NFC");
    }

    @Test
    void moreSamplesThanATrajectoryMayHoldAreRefused(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write(doc("java.lang.Double", "c", "").replace("  </DataSets>\n</GenericTrajectory>\n", "")
                    .getBytes(StandardCharsets.UTF_8));
            byte[] line = "<Datum><Time>%d</Time><Data>1</Data></Datum>\n".getBytes(StandardCharsets.UTF_8);
            StringBuilder sb = new StringBuilder();
            for (int i = 0; i <= GenericTrajectory.MAX_SAMPLES; i++) {
                sb.append("<Datum><Time>").append(i).append("</Time><Data>1</Data></Datum>\n");
                if (sb.length() > 1 << 16) {
                    out.write(sb.toString().getBytes(StandardCharsets.UTF_8));
                    sb.setLength(0);
                }
            }
            sb.append("  </DataSets>\n</GenericTrajectory>\n");
            out.write(sb.toString().getBytes(StandardCharsets.UTF_8));
            assertTrue(line.length > 0);
        }
        StorageException e = refused(file);
        assertEquals(8 + GenericTrajectory.MAX_SAMPLES, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains("more than " + GenericTrajectory.MAX_SAMPLES + " samples"), e.getMessage());
    }

    /** Writes the document with {@code filler} repeated to {@code chars} characters at the {@code @} in it. */
    private static Path big(Path dir, String template, char filler, int chars) throws IOException {
        Path file = dir.resolve("trajectory.xml");
        int at = template.indexOf('@');
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write(template.substring(0, at).getBytes(StandardCharsets.UTF_8));
            byte[] block = String.valueOf(filler).repeat(1 << 16).getBytes(StandardCharsets.UTF_8);
            for (int n = 0; n < chars; n += 1 << 16) {
                out.write(block);
            }
            out.write(template.substring(at + 1).getBytes(StandardCharsets.UTF_8));
        }
        return file;
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "attribute|<GenericTrajectory x=\"@\">|2|attribute value",
        "attribute with > inside|<GenericTrajectory x=\"@\">|2|attribute value",
        "comment|<!--@-->|2|comment",
        "processing instruction|<?pi @?>|2|processing instruction",
        "CDATA section|<Id><![CDATA[@]]></Id>|3|CDATA section",
    })
    void oversizedTokensAreRefusedBeforeTheyAreRead(String what, String token, int line, String name,
            @TempDir Path dir) throws Exception {
        String template = HEAD + token + "\n" + doc("java.lang.Double", "c", "").substring(HEAD.length());
        if (token.startsWith("<GenericTrajectory")) {
            template = doc("java.lang.Double", "c", "").replace("<GenericTrajectory>", token);
        } else if (token.startsWith("<Id>")) {
            template = doc("java.lang.Double", "c", "").replace("<Id>c</Id>", token);
        }
        char filler = what.contains(">") ? '>' : 'a';
        Path file = big(dir, template, filler, 3 * XmlSource.MAX_TOKEN_CHARS);
        StorageException e = refused(file);
        assertEquals(line, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains(name) && e.getMessage().contains(String.valueOf(XmlSource.MAX_TOKEN_CHARS)),
                e.getMessage());
    }

    @Test
    void oversizedTextIsRefusedBeforeItIsCollected(@TempDir Path dir) throws Exception {
        Path file = big(dir, doc("java.lang.Double", "@", ""), 'i', 3 * XmlInput.MAX_TEXT_CHARS);
        StorageException e = refused(file);
        assertEquals(3, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains("<Id>") && e.getMessage().contains("longer than"), e.getMessage());
    }

    @Test
    void theDeclaredEncodingIsUsedAndBadBytesNameTheirLine(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        String latin = doc("java.lang.String", "Partitionn\u00e9r", "    <Datum><Time>10</Time><Data>\u00e9t\u00e9</Data></Datum>\n")
                .replace("UTF-8", "ISO-8859-1");
        Files.write(file, latin.getBytes(Charset.forName("ISO-8859-1")));
        GenericTrajectory<?> t = reader.readFile(file);
        assertEquals("Partitionn\u00e9r", t.getID());
        assertEquals("\u00e9t\u00e9", t.getData(0));
        // the same bytes declared (or defaulting to) UTF-8 are invalid: an error naming line 3
        Files.write(file, latin.replace("ISO-8859-1", "UTF-8").getBytes(Charset.forName("ISO-8859-1")));
        StorageException e = refused(file);
        assertEquals(3, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains("not valid UTF-8"), e.getMessage());
        Files.write(file, latin.replace("ISO-8859-1", "no-such-charset").getBytes(StandardCharsets.US_ASCII));
        e = refused(file);
        assertTrue(e.getMessage().contains("no-such-charset"), e.getMessage());
        Files.write(file, ("\uFEFF" + doc("java.lang.Double", "c16", "")).replace("UTF-8", "UTF-16")
                .getBytes(StandardCharsets.UTF_16BE));
        assertEquals("c16", reader.readFile(file).getID(), "UTF-16 with its byte order mark reads");
    }
}
