package macs.ofai.learning.io.trajectory;

import java.io.Serial;
import java.nio.charset.StandardCharsets;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.IdentifierException;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.PlainNumbers;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * One pass over the bytes of a {@code trajectory.xml} in the form
 * {@link GenericTrajectoryXMLFileWriter} writes it — the form nearly every stored trajectory has —
 * straight into the trajectory's arrays: no character decoding, no XML event objects.
 *
 * <p>The form: the writer's XML declaration (or none), the writer's DOCTYPE (or none), the
 * elements of the DTD in its order without attributes, comments, processing instructions, CDATA,
 * references or self-closing tags, white space only between elements (and around numbers), and
 * nothing but printable ASCII. Within it every document is also one the full reader
 * ({@link GenericTrajectoryXMLFileReader} over StAX) reads, and to the same trajectory: the same
 * rules decide the ID, the numbers and the samples ({@link Identifiers}, {@link PlainNumbers},
 * {@link DataType#parse}, {@link GenericTrajectory#addDouble}). Anything outside it — another
 * encoding, an entity, a comment, a datum with a tab or a non-ASCII letter, and every fault — makes {@link #parse} answer null and the full
 * reader take the file, so that errors keep their wording, file and line. (Tests compare the
 * two readers on random and mutated documents.)
 *
 * <p>Not thread-safe; one instance a document.
 */
final class CanonicalTrajectoryFile {
    /** The largest file read whole into memory for this pass; larger ones are streamed by the full reader. */
    static final int MAX_BYTES = 16 << 20;

    private static final byte[] DECLARATION = ascii("<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    private static final byte[] DOCTYPE = ascii("<!DOCTYPE " + GenericTrajectoryXMLFileWriter.ROOT
            + " SYSTEM \"" + GenericTrajectoryXMLFileWriter.DTD_SYSTEM_ID + "\">");
    private static final byte[] ROOT_OPEN = ascii("<" + GenericTrajectoryXMLFileWriter.ROOT + ">");
    private static final byte[] ROOT_CLOSE = ascii("</" + GenericTrajectoryXMLFileWriter.ROOT + ">");
    private static final byte[] ID_OPEN = ascii("<Id>");
    private static final byte[] ID_CLOSE = ascii("</Id>");
    private static final byte[] TYPE_OPEN = ascii("<Type>");
    private static final byte[] TYPE_CLOSE = ascii("</Type>");
    private static final byte[] BEGIN_OPEN = ascii("<BeginOfActionApplication>");
    private static final byte[] BEGIN_CLOSE = ascii("</BeginOfActionApplication>");
    private static final byte[] END_OPEN = ascii("<EndOfActionApplication>");
    private static final byte[] END_CLOSE = ascii("</EndOfActionApplication>");
    private static final byte[] DATASETS_OPEN = ascii("<DataSets>");
    private static final byte[] DATASETS_CLOSE = ascii("</DataSets>");
    private static final byte[] DATUM_OPEN = ascii("<Datum>");
    private static final byte[] DATUM_CLOSE = ascii("</Datum>");
    private static final byte[] TIME_OPEN = ascii("<Time>");
    private static final byte[] TIME_CLOSE = ascii("</Time>");
    private static final byte[] DATA_OPEN = ascii("<Data>");
    private static final byte[] DATA_CLOSE = ascii("</Data>");
    // the writer's runs of tags, each matched at once where they are written so
    private static final byte[] DATUM_TIME = ascii("<Datum><Time>");
    private static final byte[] TIME_DATA = ascii("</Time><Data>");
    private static final byte[] DATA_DATUM = ascii("</Data></Datum>");

    /** Leaves this pass for the full reader; thrown without a stack trace. */
    private static final class NotCanonical extends RuntimeException {
        @Serial
        private static final long serialVersionUID = 1L;

        NotCanonical() {
            super(null, null, false, false);
        }
    }

    private static final NotCanonical NOT_CANONICAL = new NotCanonical();

    private final byte[] b;
    private final int n;
    private final Ascii slice;
    private int p;

    private CanonicalTrajectoryFile(byte[] b, int length) {
        this.b = b;
        this.n = length;
        this.slice = new Ascii(b);
    }

    /**
     * The trajectory in {@code bytes[0, length)}, or null where the document is not of the form
     * this pass reads (see the class description) or is faulty: the full reader decides those.
     */
    static GenericTrajectory<?> parse(byte[] bytes, int length, DataTypeRegistry registry) {
        try {
            return new CanonicalTrajectoryFile(bytes, length).read(registry);
        } catch (NotCanonical | TrajectoryDataException | IdentifierException e) {
            return null;
        }
    }

    private GenericTrajectory<?> read(DataTypeRegistry registry) {
        if (starts(DECLARATION)) {
            p += DECLARATION.length;
        }
        space();
        if (starts(DOCTYPE)) {
            p += DOCTYPE.length;
            space();
        }
        tag(ROOT_OPEN);
        tag(ID_OPEN);
        String id = text(false);
        if (id.isBlank()) {
            throw NOT_CANONICAL;
        }
        id = Identifiers.normalize("<Id>", id);
        expect(ID_CLOSE);
        tag(TYPE_OPEN);
        DataType<?> type = registry.forName(text(false).strip()).orElseThrow(() -> NOT_CANONICAL);
        expect(TYPE_CLOSE);
        tag(BEGIN_OPEN);
        long begin = longText();
        expect(BEGIN_CLOSE);
        tag(END_OPEN);
        long end = longText();
        expect(END_CLOSE);
        tag(DATASETS_OPEN);
        GenericTrajectory<?> t = type.type() == Double.class ? doubles(id) : objects(id, type);
        tag(ROOT_CLOSE);
        space();
        if (p != n) {
            throw NOT_CANONICAL;
        }
        if (begin != t.getAbsoluteBegin()) {
            t.setBeginOfApplication(begin);
        }
        if (end != t.getAbsoluteEnd()) {
            t.setEndOfApplication(end);
        }
        t.trimToSize();
        return t;
    }

    private GenericTrajectory<Double> doubles(String id) {
        GenericTrajectory<Double> t = new GenericTrajectory<>(id, Double.class,
                Math.min(GenericTrajectory.MAX_SAMPLES, Math.max(16, n / 64)));
        while (nextDatum()) {
            long time = longText();
            timeToData();
            double v = doubleText();
            dataToDatumEnd();
            t.addDouble(time, v);
        }
        return t;
    }

    /** {@code </Time>}, white space, {@code <Data>}. */
    private void timeToData() {
        if (starts(TIME_DATA)) {
            p += TIME_DATA.length;
        } else {
            expect(TIME_CLOSE);
            tag(DATA_OPEN);
        }
    }

    /** {@code </Data>}, white space, {@code </Datum>}. */
    private void dataToDatumEnd() {
        if (starts(DATA_DATUM)) {
            p += DATA_DATUM.length;
        } else {
            expect(DATA_CLOSE);
            tag(DATUM_CLOSE);
        }
    }

    private <T> GenericTrajectory<T> objects(String id, DataType<T> type) {
        GenericTrajectory<T> t = new GenericTrajectory<>(id, type.type(), 64);
        while (nextDatum()) {
            long time = longText();
            timeToData();
            T v;
            try {
                v = type.parse(text(false));
            } catch (RuntimeException e) {
                throw NOT_CANONICAL;
            }
            if (v == null) {
                throw NOT_CANONICAL;
            }
            dataToDatumEnd();
            t.add(time, v);
        }
        return t;
    }

    /** Past the next {@code <Datum><Time>}, true; past {@code </DataSets>}, false. */
    private boolean nextDatum() {
        space();
        if (starts(DATUM_TIME)) {
            p += DATUM_TIME.length;
            return true;
        }
        if (starts(DATUM_OPEN)) {
            p += DATUM_OPEN.length;
            tag(TIME_OPEN);
            return true;
        }
        expect(DATASETS_CLOSE);
        return false;
    }

    /**
     * A double as {@link XmlInput#parseDouble} reads it: the common form ({@code -?digits.digits}
     * of at most 19 significant digits) taken here, digit by digit, and computed by
     * {@link PlainNumbers#ofDecimal}; every other text, and every number that computation leaves
     * undecided, by {@link PlainNumbers#parseDouble(CharSequence)} (the same computation first).
     */
    private double doubleText() {
        int from = p;
        int i = p;
        boolean negative = i < n && b[i] == '-';
        if (negative) {
            i++;
        }
        long m = 0;
        int digits = 0;
        int exponent = 0;
        boolean any = false;
        int d;
        while (i < n && (d = b[i] - '0') >= 0 && d <= 9) {
            any = true;
            if (m != 0 || d != 0) {
                digits++;
                m = m * 10 + d;
            }
            i++;
        }
        if (i < n && b[i] == '.') {
            i++;
            while (i < n && (d = b[i] - '0') >= 0 && d <= 9) {
                any = true;
                exponent--;
                if (m != 0 || d != 0) {
                    digits++;
                    m = m * 10 + d;
                }
                i++;
            }
        }
        if (any && digits <= 19 && i < n && b[i] == '<') {
            double v = PlainNumbers.ofDecimal(negative, m, digits, exponent);
            if (!Double.isNaN(v)) {
                p = i;
                return v;
            }
        }
        int to = numberEnd();
        double v = PlainNumbers.parseDouble(slice.of(from, to));
        if (Double.isNaN(v)) {
            throw NOT_CANONICAL;
        }
        return v;
    }

    /** White space (between elements), then {@code tag}. */
    private void tag(byte[] tag) {
        space();
        expect(tag);
    }

    private void expect(byte[] literal) {
        if (!starts(literal)) {
            throw NOT_CANONICAL;
        }
        p += literal.length;
    }

    private boolean starts(byte[] literal) {
        int m = literal.length;
        if (n - p < m) {
            return false;
        }
        for (int i = 0; i < m; i++) {
            if (b[p + i] != literal[i]) {
                return false;
            }
        }
        return true;
    }

    private void space() {
        while (p < n && isSpace(b[p])) {
            p++;
        }
    }

    private static boolean isSpace(byte c) {
        return c == ' ' || c == '\n' || c == '\t' || c == '\r';
    }

    /**
     * The text up to the next '<', which must follow: printable ASCII without '&' and '>' (so no
     * reference and no "]]>"), and, where {@code spaces}, white space too.
     */
    private String text(boolean spaces) {
        int from = p;
        int to = textEnd(spaces);
        if (to - from > XmlInput.MAX_TEXT_CHARS) {
            throw NOT_CANONICAL;
        }
        return new String(b, from, to - from, StandardCharsets.ISO_8859_1);
    }

    private int textEnd(boolean spaces) {
        while (p < n) {
            byte c = b[p];
            if (c == '<') {
                return p;
            }
            if (c < ' ' ? !(spaces && isSpace(c)) : c > '~' || c == '&' || c == '>') {
                throw NOT_CANONICAL;
            }
            p++;
        }
        throw NOT_CANONICAL;
    }

    /** Where the number text beginning at {@link #p} ends (the next '<'). */
    private int numberEnd() {
        int from = p;
        int to = textEnd(true);
        if (to - from > XmlInput.MAX_TEXT_CHARS) {
            throw NOT_CANONICAL;
        }
        return to;
    }

    /**
     * A long as {@link XmlInput#longText()} reads it: {@code -?digits} of at most 18 digits taken
     * here, every other text by {@link PlainNumbers#parseLong(CharSequence)}.
     */
    private long longText() {
        int from = p;
        int i = p;
        boolean negative = i < n && b[i] == '-';
        if (negative) {
            i++;
        }
        int first = i;
        long v = 0;
        int d;
        while (i < n && i - first < 18 && (d = b[i] - '0') >= 0 && d <= 9) {
            v = v * 10 + d;
            i++;
        }
        if (i > first && i < n && b[i] == '<') {
            p = i;
            return negative ? -v : v;
        }
        int to = numberEnd();
        try {
            return PlainNumbers.parseLong(slice.of(from, to));
        } catch (NumberFormatException e) {
            throw NOT_CANONICAL;
        }
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    /** A window on ASCII bytes as characters, for the number parsers. */
    private static final class Ascii implements CharSequence {
        private final byte[] b;
        private int from;
        private int to;

        Ascii(byte[] b) {
            this.b = b;
        }

        Ascii of(int from, int to) {
            this.from = from;
            this.to = to;
            return this;
        }

        @Override
        public int length() {
            return to - from;
        }

        @Override
        public char charAt(int index) {
            return (char) (b[from + index] & 0xFF);
        }

        @Override
        public CharSequence subSequence(int start, int end) {
            return new String(b, from + start, end - start, StandardCharsets.ISO_8859_1);
        }

        @Override
        public String toString() {
            return new String(b, from, to - from, StandardCharsets.ISO_8859_1);
        }
    }
}
