package macs.ofai.learning.io.trajectory;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;

/**
 * The one-pass reading of canonical trajectory files against the full StAX reader: where the pass
 * answers, the full reader reads the same trajectory; the writer's files are all answered; every
 * other form is left to the full reader.
 */
class CanonicalTrajectoryFileTest {
    private static final GenericTrajectoryXMLFileReader FULL = new GenericTrajectoryXMLFileReader();
    private static final GenericTrajectoryXMLFileWriter WRITER = new GenericTrajectoryXMLFileWriter();
    private static final String INTERESTING = "<>&;!?-[]/\"' \t\r\n0123456789eE.+-xDatumTime#";

    private static GenericTrajectory<?> fast(byte[] b) {
        return CanonicalTrajectoryFile.parse(b, b.length, DataTypeRegistry.getDefault());
    }

    /** The full reader's answer, or null where it refuses the document. */
    private static GenericTrajectory<?> full(byte[] b) {
        try {
            return FULL.readStreaming(new ByteArrayInputStream(b), "t.xml");
        } catch (StorageException e) {
            return null;
        }
    }

    private static byte[] written(GenericTrajectory<?> t) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        WRITER.write(t, out, "t.xml");
        return out.toByteArray();
    }

    private static double value(Random r) {
        return switch (r.nextInt(12)) {
            case 0 -> 0.0;
            case 1 -> -0.0;
            case 2 -> Double.MIN_VALUE * (1 + r.nextInt(1000));
            case 3 -> Double.MAX_VALUE / (1 + r.nextInt(10));
            case 4 -> Double.MIN_NORMAL * r.nextDouble();
            case 5 -> r.nextInt(2000) - 1000;
            case 6 -> Math.scalb(r.nextDouble() - 0.5, r.nextInt(2000) - 1000);
            case 7 -> Double.longBitsToDouble(r.nextLong() & 0x7FEF_FFFF_FFFF_FFFFL) * (r.nextBoolean() ? 1 : -1);
            default -> r.nextGaussian() * Math.pow(10, r.nextInt(40) - 20);
        };
    }

    private static GenericTrajectory<Double> random(Random r) {
        StringBuilder id = new StringBuilder("ch");
        for (int i = r.nextInt(12); i > 0; i--) {
            id.append("abcXYZ019 _-.()[]".charAt(r.nextInt(17)));
        }
        GenericTrajectory<Double> t = new GenericTrajectory<>(id.toString().strip(), Double.class);
        int n = 1 + r.nextInt(r.nextBoolean() ? 5 : 400);
        long time = r.nextLong(-1_000_000_000_000L, 1_000_000_000_000L);
        for (int i = 0; i < n; i++) {
            t.addDouble(time, value(r));
            time += 1 + r.nextInt(r.nextBoolean() ? 3 : 1_000_000);
        }
        if (n > 2 && r.nextBoolean()) {
            t.setBeginOfApplication(t.getTime(1));
            t.setEndOfApplication(t.getTime(n - 2));
        }
        return t;
    }

    @Test
    void everyFileTheWriterWritesIsReadInOnePassToTheSameTrajectory() throws Exception {
        Random r = new Random(20261217);
        for (int k = 0; k < 2_000; k++) {
            GenericTrajectory<Double> t = random(r);
            byte[] b = written(t);
            GenericTrajectory<?> f = fast(b);
            assertNotNull(f, () -> "not read in one pass: " + new String(b, StandardCharsets.UTF_8));
            assertEquals(t, f);
            assertEquals(full(b), f);
        }
    }

    @Test
    void everyDataTypeIsReadAsTheFullReaderReadsIt() throws Exception {
        int answered = 0;
        for (GenericTrajectory<?> t : IoTestData.everyType(1_700_000_000_000L)) {
            byte[] b = written(t);
            GenericTrajectory<?> f = fast(b);
            assertEquals(t, full(b));
            if (f != null) {
                answered++;
                assertEquals(t, f, t.getID());
            }
        }
        // all but the awkward strings and actions (references, non-ASCII letters) in one pass
        assertEquals(IoTestData.everyType(0).size() - 2, answered);
    }

    @Test
    void whereThePassAnswersOnMutatedFilesTheFullReaderReadsTheSame() throws Exception {
        Random r = new Random(42);
        List<GenericTrajectory<?>> others = IoTestData.everyType(1_700_000_000_000L);
        int answered = 0;
        int refusedByBoth = 0;
        for (int k = 0; k < 20_000; k++) {
            GenericTrajectory<?> t = r.nextInt(4) == 0 ? others.get(r.nextInt(others.size())) : random(r);
            byte[] b = mutate(written(t), r);
            GenericTrajectory<?> f = fast(b);
            GenericTrajectory<?> s = full(b);
            if (f != null) {
                answered++;
                if (s == null) {
                    fail("the pass read what the full reader refuses: " + new String(b, StandardCharsets.UTF_8));
                }
                assertEquals(s, f, () -> new String(b, StandardCharsets.UTF_8));
            } else if (s == null) {
                refusedByBoth++;
            }
        }
        // Both kinds must occur, or the comparison shows nothing.
        assertTrue(answered > 500, "mutants read in one pass: " + answered);
        assertTrue(refusedByBoth > 1_000, "mutants refused: " + refusedByBoth);
    }

    private static byte[] mutate(byte[] b, Random r) {
        byte[] m = b;
        for (int edits = 1 + r.nextInt(3); edits > 0; edits--) {
            int at = r.nextInt(m.length);
            byte c = (byte) (r.nextInt(8) == 0 ? r.nextInt(256) : INTERESTING.charAt(r.nextInt(INTERESTING.length())));
            m = switch (r.nextInt(4)) {
                case 0 -> { // replace
                    byte[] x = m.clone();
                    x[at] = c;
                    yield x;
                }
                case 1 -> { // insert
                    byte[] x = new byte[m.length + 1];
                    System.arraycopy(m, 0, x, 0, at);
                    x[at] = c;
                    System.arraycopy(m, at, x, at + 1, m.length - at);
                    yield x;
                }
                case 2 -> { // delete
                    byte[] x = new byte[m.length - 1];
                    System.arraycopy(m, 0, x, 0, at);
                    System.arraycopy(m, at + 1, x, at, m.length - at - 1);
                    yield x;
                }
                default -> { // repeat a run
                    int len = Math.min(m.length - at, 1 + r.nextInt(40));
                    byte[] x = new byte[m.length + len];
                    System.arraycopy(m, 0, x, 0, at + len);
                    System.arraycopy(m, at, x, at + len, m.length - at);
                    yield x;
                }
            };
        }
        return m;
    }

    @Test
    void otherFormsAreLeftToTheFullReader() throws Exception {
        GenericTrajectory<Double> t = new GenericTrajectory<>("s", Double.class);
        t.addDouble(0, 1.5);
        t.addDouble(10, 2.5);
        String doc = new String(written(t), StandardCharsets.UTF_8);
        String[] others = {
            doc.replace("<DataSets>", "<DataSets><!-- a comment -->"),
            doc.replace("<Id>s</Id>", "<Id>&#115;</Id>"),
            doc.replace("<Datum>", "<Datum >"),
            doc.replace("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", "<?xml version='1.0'?>"),
            doc.replace("<Data>1.5</Data>", "<Data><![CDATA[1.5]]></Data>"),
            doc.replace("<Id>s</Id>", "<Id>\u00e9</Id>"),
        };
        for (String o : others) {
            byte[] b = o.getBytes(StandardCharsets.UTF_8);
            assertNull(fast(b), o);
            assertEquals(full(b), FULL.readFile(file(b)), o);
        }
        // text data is read in one pass too, unless it holds a character outside printable ASCII
        GenericTrajectory<String> strings = new GenericTrajectory<>("s", String.class);
        strings.add(0, "x");
        assertEquals(strings, fast(written(strings)));
        strings.add(1, "a\tb");
        assertNull(fast(written(strings)));
        assertEquals(strings, full(written(strings)));
    }

    @Test
    void lineEndsAndSpacesBetweenElementsAreStillTheCanonicalForm() throws Exception {
        GenericTrajectory<Double> t = new GenericTrajectory<>("s", Double.class);
        t.addDouble(0, 1.5);
        t.addDouble(10, -2.5e-7);
        String doc = new String(written(t), StandardCharsets.UTF_8).replace("\n", "\r\n")
                .replace("<Data>1.5</Data>", "<Data> 1.5\t</Data>").replace("</Datum>", "\n </Datum>");
        byte[] b = doc.getBytes(StandardCharsets.UTF_8);
        assertEquals(t, fast(b));
        assertEquals(t, full(b));
    }

    @Test
    void faultyFilesKeepTheFullReadersMessage() throws Exception {
        GenericTrajectory<Double> t = new GenericTrajectory<>("s", Double.class);
        t.addDouble(0, 1.5);
        t.addDouble(10, 2.5);
        String doc = new String(written(t), StandardCharsets.UTF_8).replace("<Time>10</Time>", "<Time>0</Time>");
        Path f = dir.resolve("trajectory.xml");
        Files.writeString(f, doc);
        StorageException fromFile = assertThrows(StorageException.class, () -> FULL.readFile(f));
        StorageException streamed = assertThrows(StorageException.class,
                () -> FULL.readStreaming(new ByteArrayInputStream(doc.getBytes(StandardCharsets.UTF_8)), f.toString()));
        assertEquals(streamed.getMessage(), fromFile.getMessage());
        assertTrue(fromFile.getMessage().startsWith(f + ":10:"), fromFile.getMessage());
    }

    @TempDir
    Path dir;

    private Path file(byte[] b) throws Exception {
        Path f = Files.createTempFile(dir, "t", ".xml");
        Files.write(f, b);
        return f;
    }
}
