package macs.ofai.learning.io.xml;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Random;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.data.PlainNumbers;

import macs.ofai.learning.io.IoTestData;
import macs.ofai.learning.io.StorageException;

/** The XML helpers: text and attributes survive exactly; navigation errors name the line. */
class XmlOutputInputTest {

    private static byte[] write(XmlWriterBody body) throws Exception {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        XmlOutput out = XmlOutput.utf8(bytes, "mem");
        out.declaration();
        body.write(out);
        out.finish();
        return bytes.toByteArray();
    }

    private interface XmlWriterBody {
        void write(XmlOutput out) throws Exception;
    }

    @Test
    void textAndAttributesRoundTripExactly() throws Exception {
        byte[] xml = write(out -> {
            out.start("Root").attribute("class", "x.Y");
            for (String s : IoTestData.AWKWARD) {
                out.start("Item").attribute("value", s).text(s).end();
            }
            out.element("Number", -0.0).element("Long", Long.MIN_VALUE).element("Flag", true);
            out.end();
        });
        try (XmlInput in = XmlInput.of(new ByteArrayInputStream(xml), "mem", null, null)) {
            in.enterRoot("Root");
            assertEquals("x.Y", in.attribute("class"));
            for (String s : IoTestData.AWKWARD) {
                in.requireChild("Item");
                assertEquals(s, in.attribute("value"), "attribute");
                assertEquals(s, in.text(), "text");
            }
            in.requireChild("Number");
            assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(in.doubleText()));
            in.requireChild("Long");
            assertEquals(Long.MIN_VALUE, in.longText());
            in.requireChild("Flag");
            assertTrue(in.booleanText());
            in.requireEnd();
            in.requireDocumentEnd();
        }
    }

    @Test
    void outputIsIndentedAndWellFormed() throws Exception {
        String xml = new String(write(out -> out.start("A").start("B").element("C", "1").end().start("D").end().end()),
                StandardCharsets.UTF_8);
        assertEquals("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<A>\n  <B>\n    <C>1</C>\n  </B>\n  <D/>\n</A>\n", xml);
    }

    @Test
    void whatXmlCannotHoldIsRefused() {
        StorageException e = assertThrows(StorageException.class, () -> write(out -> out.start("A").text("bell\u0007")));
        assertTrue(e.getMessage().contains("U+0007"), e.getMessage());
        assertThrows(StorageException.class, () -> write(out -> out.start("A").text("\ud800 alone")));
        assertThrows(StorageException.class, () -> write(out -> out.start("A").text("\uffff")));
        assertThrows(StorageException.class, () -> write(out -> out.element("A", Double.NaN)));
        assertThrows(StorageException.class, () -> write(out -> out.start("A")), "left open");
        assertThrows(IllegalArgumentException.class, () -> write(out -> out.start("1bad")));
    }

    @Test
    void navigationErrorsNameTheLine() throws Exception {
        String xml = "<?xml version=\"1.0\"?>\n<A>\n  <B>1</B>\n  <C>x</C>\n</A>\n";
        try (XmlInput in = XmlInput.of(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "f.xml", null, null)) {
            in.enterRoot("A");
            in.requireChild("B");
            assertEquals(1, in.intText());
            StorageException e = assertThrows(StorageException.class, () -> in.requireChild("D"));
            assertEquals(4, e.getLine());
            assertEquals("f.xml", e.getFile());
            assertTrue(e.getMessage().startsWith("f.xml:4: expected <D>"), e.getMessage());
        }
        try (XmlInput in = XmlInput.of(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "f.xml", null, null)) {
            in.enterRoot("A");
            in.requireChild("B");
            in.skipElement();
            in.requireChild("C");
            StorageException e = assertThrows(StorageException.class, in::doubleText);
            assertTrue(e.getMessage().contains("<C> is not a number: 'x'"), e.getMessage());
        }
    }

    @Test
    void numberParsingAgreesWithTheJdkBitForBit() {
        Random r = new Random(11);
        for (int i = 0; i < 200_000; i++) {
            double d = switch (i % 6) {
                case 0 -> r.nextDouble();
                case 1 -> Math.round(r.nextGaussian() * 1e6) / 1000.0;
                case 2 -> Double.longBitsToDouble(r.nextLong());
                case 3 -> r.nextInt() * Math.pow(10, r.nextInt(40) - 20);
                case 4 -> (double) r.nextLong();
                default -> Math.scalb(r.nextDouble(), r.nextInt(2000) - 1000);
            };
            if (Double.isNaN(d)) {
                continue;
            }
            String s = i % 12 < 6 ? Double.toString(d) : String.valueOf(r.nextInt(100000)) + "." + r.nextInt(1000)
                    + (r.nextBoolean() ? "e" + (r.nextInt(60) - 30) : "");
            double expected = Double.parseDouble(s);
            assertEquals(Double.doubleToRawLongBits(expected), Double.doubleToRawLongBits(PlainNumbers.parseDouble(s)), s);
            assertEquals(Double.doubleToRawLongBits(expected),
                    Double.doubleToRawLongBits(PlainNumbers.parseDouble(" \n" + s + "\t")), s);
        }
        for (String bad : new String[] {"", " ", "-", ".", "e5", "1e", "1.2.3", "0x", "one", "1,5", "NaN"}) {
            assertTrue(Double.isNaN(PlainNumbers.parseDouble(bad)), bad);
        }
        assertTrue(Double.isNaN(PlainNumbers.parseDouble("Infinity")), "Infinity is not a plain decimal number");
        assertEquals(-0.0, PlainNumbers.parseDouble("-0"));
        assertFalse(Double.isNaN(PlainNumbers.parseDouble("+1.5E-3")));
        assertEquals(1.5e-3, PlainNumbers.parseDouble("+1.5E-3"));
    }
}
