package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.io.StorageException;

/** Bad trajectory.xml files: each refused with an error naming the file and the line. */
class GenericTrajectoryXMLFileReaderErrorsTest {
    private static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            + "<!DOCTYPE GenericTrajectory SYSTEM \"GenericTrajectory.dtd\">\n";

    private final GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();

    private static String doc(String type, String data) {
        return HEAD + "<GenericTrajectory>\n"           // line 3
                + "  <Id>Channel A</Id>\n"               // 4
                + "  <Type>" + type + "</Type>\n"        // 5
                + "  <BeginOfActionApplication>10</BeginOfActionApplication>\n" // 6
                + "  <EndOfActionApplication>30</EndOfActionApplication>\n"     // 7
                + "  <DataSets>\n"                       // 8
                + data                                   // 9...
                + "  </DataSets>\n</GenericTrajectory>\n";
    }

    private StorageException refused(Path dir, String xml) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, xml);
        StorageException e = assertThrows(StorageException.class, () -> reader.readFile(file));
        assertEquals(file.toString(), e.getFile());
        assertTrue(e.getMessage().startsWith(file + ":" + e.getLine() + ": "), e.getMessage());
        return e;
    }

    @Test
    void aGoodFileReads(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("trajectory.xml");
        Files.writeString(file, doc("java.lang.Double", "    <Datum><Time>10</Time><Data>1.5</Data></Datum>\n"
                + "    <Datum>\n      <Time> 20 </Time>\n      <Data> 2.5 </Data>\n    </Datum>\n"));
        GenericTrajectory<?> t = reader.readFile(file);
        GenericTrajectory<Double> expected = GenericTrajectory.ofDoubles("Channel A", new long[] {10, 20},
                new double[] {1.5, 2.5});
        expected.setEndOfApplication(30);
        assertEquals(expected, t);
        assertEquals(30, t.getEndOfApplication());
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "equal stamps|<Datum><Time>10</Time><Data>1</Data></Datum>\\n<Datum><Time>10</Time><Data>2</Data></Datum>\\n|10|repeats",
        "falling stamps|<Datum><Time>10</Time><Data>1</Data></Datum>\\n<Datum><Time>5</Time><Data>2</Data></Datum>\\n|10|falls behind",
        "NaN|<Datum><Time>10</Time><Data>1</Data></Datum>\\n<Datum><Time>11</Time><Data>NaN</Data></Datum>\\n|10|NaN",
        "unparsable double|<Datum><Time>10</Time><Data>1,5</Data></Datum>\\n|9|not a number",
        "unparsable time|<Datum><Time>ten</Time><Data>1</Data></Datum>\\n|9|not an integer",
        "missing Data|<Datum><Time>10</Time></Datum>\\n|9|missing <Data>",
        "missing Time|<Datum><Data>1</Data></Datum>\\n|9|expected <Time>",
        "extra element|<Datum><Time>10</Time><Data>1</Data><Extra/></Datum>\\n|9|unexpected element <Extra>",
        "wrong element|<Sample><Time>10</Time><Data>1</Data></Sample>\\n|9|expected <Datum>",
        "stray text|<Datum>oops<Time>10</Time><Data>1</Data></Datum>\\n|9|unexpected text",
        "element in Data|<Datum><Time>10</Time><Data><b>1</b></Data></Datum>\\n|9|may hold only text",
    })
    void badData(String what, String data, int line, String message, @TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("java.lang.Double", data.replace("\\n", "\n")));
        assertEquals(line, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains(message), what + ": " + e.getMessage());
    }

    @Test
    void unparsableDatumOfAnotherType(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("macs.ofai.learning.data.types.ColorBlob",
                "    <Datum><Time>10</Time><Data>x=1 y=2</Data></Datum>\n"));
        assertEquals(9, e.getLine());
        assertTrue(e.getMessage().contains("is not a macs.ofai.learning.data.types.ColorBlob"), e.getMessage());
    }

    @Test
    void typeOutsideTheRegistryIsRefusedWithoutLoadingIt(@TempDir Path dir) throws Exception {
        // A class that exists on the class path but is no registered data type.
        StorageException e = refused(dir, doc("java.io.File", "    <Datum><Time>10</Time><Data>/etc/passwd</Data></Datum>\n"));
        assertEquals(5, e.getLine());
        assertTrue(e.getMessage().contains("unknown <Type> 'java.io.File'"), e.getMessage());
        e = refused(dir, doc("com.example.Evil", ""));
        assertTrue(e.getMessage().contains("com.example.Evil"), e.getMessage());
    }

    @Test
    void missingElementsAreNamed(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, HEAD + "<GenericTrajectory>\n  <Id>x</Id>\n"
                + "  <BeginOfActionApplication>1</BeginOfActionApplication>\n</GenericTrajectory>\n");
        assertEquals(5, e.getLine());
        assertTrue(e.getMessage().contains("expected <Type>"), e.getMessage());
        e = refused(dir, HEAD + "<GenericTrajectory>\n  <Id>x</Id>\n  <Type>java.lang.Double</Type>\n"
                + "  <BeginOfActionApplication>1</BeginOfActionApplication>\n"
                + "  <EndOfActionApplication>2</EndOfActionApplication>\n</GenericTrajectory>\n");
        assertTrue(e.getMessage().contains("missing <DataSets>"), e.getMessage());
        e = refused(dir, HEAD + "<Trajectory/>\n");
        assertTrue(e.getMessage().contains("root element is <Trajectory>"), e.getMessage());
        e = refused(dir, HEAD + "<GenericTrajectory>\n  <Id>  </Id>\n</GenericTrajectory>\n");
        assertTrue(e.getMessage().contains("<Id> is empty"), e.getMessage());
    }

    @Test
    void malformedXmlNamesTheLine(@TempDir Path dir) throws Exception {
        StorageException e = refused(dir, doc("java.lang.Double",
                "    <Datum><Time>10</Time><Data>1</Data></Datum>\n    <Datum><Time>11</Time><Data>2</Datum>\n"));
        assertEquals(10, e.getLine(), e.getMessage());
        assertTrue(e.getMessage().contains("malformed XML"), e.getMessage());
        e = refused(dir, doc("java.lang.Double", "    <Datum><Time>10</Time><Data>1 &bogus; </Data></Datum>\n"));
        assertEquals(9, e.getLine(), e.getMessage());
        e = refused(dir, "");
        assertTrue(e.getMessage().contains("malformed XML") || e.getMessage().contains("no root"), e.getMessage());
        e = refused(dir, doc("java.lang.Double", "") + "<second/>");
        assertTrue(e.getMessage().contains("malformed XML") || e.getMessage().contains("after the root"), e.getMessage());
    }

    @Test
    void truncatedFileIsRefused(@TempDir Path dir) throws Exception {
        String full = doc("java.lang.Double", "    <Datum><Time>10</Time><Data>1</Data></Datum>\n");
        StorageException e = refused(dir, full.substring(0, full.length() - 30));
        assertTrue(e.getMessage().contains("malformed XML") || e.getMessage().contains("end of document"), e.getMessage());
    }

    @Test
    void missingFileIsNamed(@TempDir Path dir) {
        Path file = dir.resolve("nope/trajectory.xml");
        StorageException e = assertThrows(StorageException.class, () -> reader.readFile(file));
        assertEquals(file.toString(), e.getFile());
        assertTrue(e.getMessage().contains("does not exist"), e.getMessage());
        assertFalse(Files.exists(file));
    }
}
