package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.Xmllint;

/** Every data type written to trajectory.xml and read back equal; the files valid for xmllint. */
class GenericTrajectoryXMLFileRoundTripTest {
    private final GenericTrajectoryXMLFileWriter writer = new GenericTrajectoryXMLFileWriter();
    private final GenericTrajectoryXMLFileReader reader = new GenericTrajectoryXMLFileReader();

    @Test
    void everyDataTypeRoundTrips(@TempDir Path dir) throws Exception {
        for (GenericTrajectory<?> t : IoTestData.everyType(1_700_000_000_000L)) {
            t.setBeginOfApplication(1_700_000_000_030L);
            t.setEndOfApplication(1_700_000_000_041L);
            Path file = dir.resolve(t.getType().getSimpleName() + ".xml");
            writer.writeFile(t, file);
            GenericTrajectory<?> back = reader.readFile(file);
            assertEquals(t, back, t.getType().getName());
            assertEquals(t.getType(), back.getType());
            assertEquals(t.getID(), back.getID());
            for (int i = 0; i < t.size(); i++) {
                assertEquals(t.getData(i), back.getData(i), t.getID() + " sample " + i);
                assertEquals(t.getTime(i), back.getTime(i));
            }
        }
    }

    @Test
    void awkwardStringsSurviveExactly(@TempDir Path dir) throws Exception {
        GenericTrajectory<String> t = IoTestData.of("  id with <&> \"quotes\" and spaces  ", String.class, 0,
                IoTestData.AWKWARD);
        Path file = dir.resolve("strings.xml");
        writer.writeFile(t, file);
        GenericTrajectory<?> back = reader.readFile(file);
        assertEquals(t.getID(), back.getID());
        for (int i = 0; i < t.size(); i++) {
            assertEquals(IoTestData.AWKWARD.get(i), back.getData(i), "string " + i);
        }
        // The carriage return is a character reference, not a raw CR that parsers would normalise.
        assertTrue(Files.readString(file).contains("&#13;"));
    }

    @Test
    void markersAreTheEffectiveBeginAndEnd(@TempDir Path dir) throws Exception {
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", new long[] {10, 20, 30}, new double[] {1, 2, 3});
        Path file = dir.resolve("t.xml");
        writer.writeFile(t, file);
        String xml = Files.readString(file);
        assertTrue(xml.contains("<BeginOfActionApplication>10</BeginOfActionApplication>"), xml);
        assertTrue(xml.contains("<EndOfActionApplication>30</EndOfActionApplication>"), xml);
        assertTrue(xml.contains("<Datum><Time>20</Time><Data>2.0</Data></Datum>"), xml);
        GenericTrajectory<?> back = reader.readFile(file);
        assertEquals(t, back);
        assertFalse(back.hasBeginOfApplication(), "a default begin is left unset");

        t.setBeginOfApplication(15);
        t.setEndOfApplication(99);
        writer.writeFile(t, file);
        back = reader.readFile(file);
        assertEquals(15, back.getBeginOfApplication());
        assertEquals(99, back.getEndOfApplication());
        assertEquals(t, back);
    }

    @Test
    void emptyTrajectoryRoundTrips(@TempDir Path dir) throws Exception {
        GenericTrajectory<Double> t = new GenericTrajectory<>("nothing", Double.class);
        t.setBeginOfApplication(5);
        t.setEndOfApplication(7);
        writer.write(t, dir.resolve("nothing").toString());
        GenericTrajectory<?> back = reader.read(dir.resolve("nothing").toString());
        assertEquals(t, back);
        assertEquals(0, back.size());
    }

    @Test
    void doublesAreReadIntoThePrimitiveArrayBitForBit(@TempDir Path dir) throws Exception {
        GenericTrajectory<Double> t = IoTestData.doubles("numbers", 0, 5000, 42);
        Path file = dir.resolve("n.xml");
        writer.writeFile(t, file);
        GenericTrajectory<?> back = reader.readFile(file);
        assertTrue(back.isNumeric());
        double[] a = t.doubleValues();
        double[] b = back.doubleValues();
        for (int i = 0; i < a.length; i++) {
            assertEquals(Double.doubleToRawLongBits(a[i]), Double.doubleToRawLongBits(b[i]), "sample " + i + ": " + a[i]);
        }
    }

    @Test
    void writtenFilesAreValidForXmllint(@TempDir Path dir) throws Exception {
        Xmllint.require();
        List<Path> files = new ArrayList<>();
        int i = 0;
        for (GenericTrajectory<?> t : IoTestData.everyType(0)) {
            Path file = dir.resolve("t" + i++ + ".xml");
            writer.writeFile(t, file);
            files.add(file);
        }
        Path empty = dir.resolve("empty.xml");
        writer.writeFile(new GenericTrajectory<>("empty", String.class), empty);
        files.add(empty);
        Xmllint.Result valid = Xmllint.valid(files);
        assertEquals(0, valid.exit(), valid.output());
        Xmllint.Result dtdValid = Xmllint.dtdValid(files);
        assertEquals(0, dtdValid.exit(), dtdValid.output());
    }

    @Test
    void xmllintRejectsAFileThatBreaksTheDtd(@TempDir Path dir) throws Exception {
        // The check above must be able to fail: swap Type and Id, which the DTD forbids.
        Xmllint.require();
        Path file = dir.resolve("bad.xml");
        writer.writeFile(GenericTrajectory.ofDoubles("c", new long[] {1}, new double[] {1}), file);
        String xml = Files.readString(file).replace("<Id>c</Id>\n  <Type>java.lang.Double</Type>",
                "<Type>java.lang.Double</Type>\n  <Id>c</Id>");
        Files.writeString(file, xml);
        assertTrue(Xmllint.valid(List.of(file)).exit() != 0);
        assertTrue(Xmllint.dtdValid(List.of(file)).exit() != 0);
    }

    @Test
    void factoriesFindTheBuiltIns() throws Exception {
        assertInstanceOf(GenericTrajectoryXMLFileWriter.class, TrajectoryWriterFactory.getWriter(MediaType.FILESYSTEM));
        assertInstanceOf(GenericTrajectoryXMLFileReader.class,
                TrajectoryReaderFactory.getReader(" FileSystem ", MediaType.DEFAULT_PACKAGE));
        assertInstanceOf(GenericTrajectoryXMLFileReader.class,
                TrajectoryReaderFactory.getReader("filesystem", "macs.ofai.learning.io.trajectory"));
        var e = org.junit.jupiter.api.Assertions.assertThrows(macs.ofai.learning.io.StorageException.class,
                () -> TrajectoryReaderFactory.getReader("database"));
        assertTrue(e.getMessage().contains("database"), e.getMessage());
        org.junit.jupiter.api.Assertions.assertThrows(macs.ofai.learning.io.StorageException.class,
                () -> TrajectoryWriterFactory.getWriter("filesystem", "org.example.elsewhere"));
    }

    @Test
    void streamFormIsUtf8WithTheDoctype() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        writer.write(IoTestData.of("ü", String.class, 0, List.of("日本")), out, "mem");
        String xml = out.toString(StandardCharsets.UTF_8);
        assertTrue(xml.startsWith("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<!DOCTYPE GenericTrajectory SYSTEM \"GenericTrajectory.dtd\">\n<GenericTrajectory>\n  <Id>ü</Id>"), xml);
        assertEquals(IoTestData.of("ü", String.class, 0, List.of("日本")),
                reader.read(new java.io.ByteArrayInputStream(out.toByteArray()), "mem"));
    }
}
