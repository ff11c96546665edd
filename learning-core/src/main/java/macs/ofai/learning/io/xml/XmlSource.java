package macs.ofai.learning.io.xml;

import java.io.BufferedInputStream;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.Reader;
import java.io.Serial;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.Charset;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.IllegalCharsetNameException;
import java.nio.charset.StandardCharsets;
import java.nio.charset.UnsupportedCharsetException;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The characters of an XML document, decoded as its XML declaration (or byte order mark) says,
 * strictly, and bounded: what the project's XML readers hand their parser instead of the raw bytes.
 *
 * <p>Encoding: a byte order mark decides (UTF-8, UTF-16 BE/LE, UTF-32 BE/LE); else the
 * {@code encoding} of the XML declaration; else UTF-8 (XML 1.0, section 4.3.3). An encoding the
 * JDK does not know is refused; so is one declared as 16- or 32-bit in a document written in an
 * 8-bit one. Bytes that are not valid in the encoding are an error naming the line they are on,
 * never replacement characters.
 *
 * <p>Bounds: the JDK's parser reads an attribute value, a comment, a processing instruction, a
 * CDATA section and the DOCTYPE whole into memory before it reports them, so a file of a single
 * 300 MB comment would exhaust the heap. This source refuses any of them, and any single tag,
 * longer than {@link #MAX_TOKEN_CHARS} characters (1 Mi), naming the line where it began. (Element
 * text is reported in chunks; {@link XmlInput} bounds it where it collects it.)
 */
public final class XmlSource {
    /** The longest attribute value, comment, processing instruction, CDATA section, DOCTYPE or tag: 1 Mi characters. */
    public static final int MAX_TOKEN_CHARS = 1 << 20;

    private static final Pattern ENCODING = Pattern.compile(
            "^<\\?xml\\s[^>]*?encoding\\s*=\\s*(\"([^\"]*)\"|'([^']*)')");

    private XmlSource() {
    }

    /** A fault of the source: bad bytes, an unknown encoding, a token beyond the bounds. Carries file and line. */
    public static final class SourceException extends IOException {
        @Serial
        private static final long serialVersionUID = 1L;
        private final String file;
        private final int line;
        private final String problem;

        SourceException(String file, int line, String problem, Throwable cause) {
            super((file == null ? "" : file + " ") + "line " + line + ": " + problem, cause);
            this.file = file;
            this.line = line;
            this.problem = problem;
        }

        /** The file named, or null. */
        public String file() {
            return file;
        }

        /** The line (1-based). */
        public int line() {
            return line;
        }

        /** What is wrong, without file and line. */
        public String problem() {
            return problem;
        }
    }

    /**
     * A reader of the document in {@code in} (closed with the reader): decoded per its
     * declaration, strictly, and bounded (see the class description).
     *
     * @param file the name used in errors
     * @throws SourceException if the encoding is unknown or inconsistent
     * @throws IOException     if {@code in} fails
     */
    public static Reader reader(InputStream in, String file) throws IOException {
        BufferedInputStream b = new BufferedInputStream(in, 64 * 1024);
        b.mark(1024);
        byte[] head = b.readNBytes(1024);
        b.reset();
        Detected d = detect(head, file);
        b.skipNBytes(d.bomLength);
        return new Guarded(new StrictDecoder(b, d.charset), file, d.charset);
    }

    /**
     * The whole document in {@code bytes} as text, decoded per its declaration and strictly, without
     * the byte order mark (for readers that must edit the text before parsing it).
     *
     * @throws SourceException naming the line of the first invalid byte, or an unknown encoding
     */
    public static String decode(byte[] bytes, String file) throws SourceException {
        Detected d = detect(bytes, file);
        try (Reader r = new Guarded(new StrictDecoder(new ByteArrayInputStream(bytes, d.bomLength,
                bytes.length - d.bomLength), d.charset), file, d.charset)) {
            StringBuilder sb = new StringBuilder(bytes.length);
            char[] buf = new char[8192];
            for (int n; (n = r.read(buf)) > 0; ) {
                sb.append(buf, 0, n);
            }
            return sb.toString();
        } catch (SourceException e) {
            throw e;
        } catch (IOException e) {
            throw new SourceException(file, 1, "cannot be decoded: " + e.getMessage(), e);
        }
    }

    /** The encoding {@code head} (the first bytes of a document) declares or implies. */
    public static Charset encodingOf(byte[] head, String file) throws SourceException {
        return detect(head, file).charset;
    }

    private record Detected(Charset charset, int bomLength) {
    }

    private static Detected detect(byte[] h, String file) throws SourceException {
        int n = h.length;
        if (n >= 4 && h[0] == 0 && h[1] == 0 && (h[2] & 0xFF) == 0xFE && (h[3] & 0xFF) == 0xFF) {
            return new Detected(Charset.forName("UTF-32BE"), 4);
        }
        if (n >= 4 && (h[0] & 0xFF) == 0xFF && (h[1] & 0xFF) == 0xFE && h[2] == 0 && h[3] == 0) {
            return new Detected(Charset.forName("UTF-32LE"), 4);
        }
        if (n >= 3 && (h[0] & 0xFF) == 0xEF && (h[1] & 0xFF) == 0xBB && (h[2] & 0xFF) == 0xBF) {
            return checked(new Detected(StandardCharsets.UTF_8, 3), h, 3, file);
        }
        if (n >= 2 && (h[0] & 0xFF) == 0xFE && (h[1] & 0xFF) == 0xFF) {
            return new Detected(StandardCharsets.UTF_16BE, 2);
        }
        if (n >= 2 && (h[0] & 0xFF) == 0xFF && (h[1] & 0xFF) == 0xFE) {
            return new Detected(StandardCharsets.UTF_16LE, 2);
        }
        if (n >= 4 && h[0] == 0 && h[1] == '<' && h[2] == 0 && h[3] == '?') {
            return new Detected(StandardCharsets.UTF_16BE, 0);
        }
        if (n >= 4 && h[0] == '<' && h[1] == 0 && h[2] == '?' && h[3] == 0) {
            return new Detected(StandardCharsets.UTF_16LE, 0);
        }
        return checked(new Detected(StandardCharsets.UTF_8, 0), h, 0, file);
    }

    /** An 8-bit document: the declared encoding, which must be one of the ASCII-compatible ones. */
    private static Detected checked(Detected dflt, byte[] h, int from, String file) throws SourceException {
        String head = new String(h, from, h.length - from, StandardCharsets.ISO_8859_1);
        if (!head.startsWith("<?xml")) {
            return dflt;
        }
        int end = head.indexOf("?>");
        Matcher m = ENCODING.matcher(end >= 0 ? head.substring(0, end + 2) : head);
        if (!m.find()) {
            return dflt;
        }
        String name = m.group(2) != null ? m.group(2) : m.group(3);
        Charset c;
        try {
            c = Charset.forName(name.strip());
        } catch (IllegalCharsetNameException | UnsupportedCharsetException e) {
            throw new SourceException(file, 1, "the XML declaration names encoding '" + name
                    + "', which this Java runtime does not know", e);
        }
        String probe = "<?xml";
        if (!new String(probe.getBytes(c), StandardCharsets.ISO_8859_1).equals(probe)) {
            throw new SourceException(file, 1, "the XML declaration names encoding '" + name
                    + "', but the file is written in an 8-bit encoding (no byte order mark)", null);
        }
        if (dflt.bomLength > 0 && !c.equals(StandardCharsets.UTF_8)) {
            throw new SourceException(file, 1, "the file starts with a UTF-8 byte order mark but declares encoding '"
                    + name + "'", null);
        }
        return new Detected(c, dflt.bomLength);
    }

    /**
     * Characters decoded strictly: bytes that are not valid in the charset raise a
     * {@link CharacterCodingException}, but only once every character before them has been
     * delivered (the JDK's stream decoder throws at once, losing where the bad byte lies).
     */
    private static final class StrictDecoder extends Reader {
        private final InputStream in;
        private final CharsetDecoder decoder;
        private final ByteBuffer bytes = ByteBuffer.allocate(1 << 16);
        private CoderResult pending;
        private boolean eof;
        private boolean flushed;

        StrictDecoder(InputStream in, Charset charset) {
            this.in = in;
            this.decoder = charset.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT);
            bytes.flip();
        }

        @Override
        public int read(char[] buf, int off, int len) throws IOException {
            if (len == 0) {
                return 0;
            }
            if (pending != null) {
                CoderResult p = pending;
                pending = null;
                p.throwException();
            }
            if (flushed) {
                return -1;
            }
            CharBuffer out = CharBuffer.wrap(buf, off, len);
            while (true) {
                CoderResult r = decoder.decode(bytes, out, eof);
                if (r.isError()) {
                    if (out.position() > off) {
                        pending = r;
                        return out.position() - off;
                    }
                    r.throwException();
                }
                if (r.isOverflow() || (out.position() > off && !eof)) {
                    return out.position() - off;
                }
                if (eof) {
                    r = decoder.flush(out);
                    if (r.isOverflow()) {
                        return out.position() - off;
                    }
                    flushed = true;
                    if (r.isError()) {
                        r.throwException();
                    }
                    return out.position() > off ? out.position() - off : -1;
                }
                bytes.compact();
                int n = in.read(bytes.array(), bytes.position(), bytes.remaining());
                if (n < 0) {
                    eof = true;
                } else {
                    bytes.position(bytes.position() + n);
                }
                bytes.flip();
            }
        }

        @Override
        public void close() throws IOException {
            in.close();
        }
    }

    /**
     * Decoded characters, with the line counted and the bounded tokens measured as they pass. Each
     * state scans ahead for the few characters that end it, so that the common case costs a tight
     * loop a character, not a dispatch.
     */
    private static final class Guarded extends Reader {
        private static final int TEXT = 0;
        private static final int OPEN = 1;        // after '<'
        private static final int BANG = 2;        // after "<!"
        private static final int BANG_DASH = 3;   // after "<!-"
        private static final int COMMENT = 4;
        private static final int PI = 5;
        private static final int CDATA_START = 6; // after "<![" up to the second '['
        private static final int CDATA = 7;
        private static final int TAG = 8;
        private static final int DOCTYPE = 9;

        private final Reader in;
        private final String file;
        private final Charset charset;
        private int line = 1;
        private int state = TEXT;
        private long tokenLength;
        private int tokenLine;
        private char quote;
        private int run;      // '-' before '>' in a comment, '?' before '>', ']' before '>' in CDATA
        private int depth;    // '[' nesting of a DOCTYPE
        private int start;    // where the chunk being scanned begins
        private char last;    // the last character of the previous chunk

        Guarded(Reader in, String file, Charset charset) {
            this.in = in;
            this.file = file;
            this.charset = charset;
        }

        @Override
        public int read(char[] buf, int off, int len) throws IOException {
            int n;
            try {
                n = in.read(buf, off, len);
            } catch (CharacterCodingException e) {
                throw new SourceException(file, line, "bytes that are not valid " + charset.name()
                        + " (decoding follows the XML declaration; without one the file must be UTF-8)", e);
            }
            if (n > 0) {
                start = off;
                scan(buf, off, off + n);
                last = buf[off + n - 1];
            }
            return n;
        }

        /** Counts a line end; called for every '\\n' and '\\r' with the character before it (CR LF is one). */
        private void newline(char c, char previous) {
            if (c == '\r' || previous != '\r') {
                line++;
            }
        }

        private void scan(char[] b, int i, int end) throws SourceException {
            while (i < end) {
                if (state == TEXT) {
                    i = text(b, i, end);
                } else if (state == TAG) {
                    int j = tagEnd(b, i, end);
                    grow(j - i, quote != 0 ? "attribute value" : "tag");
                    if (j < end) {
                        state = TEXT;
                        j++;
                    }
                    i = j;
                } else {
                    char c = b[i];
                    if (c == '\n' || c == '\r') {
                        newline(c, i > start ? b[i - 1] : last);
                    }
                    step(c);
                    i++;
                }
            }
        }

        /**
         * Text and ordinary tags, the bulk of a document, in one loop; returns where another state
         * begins (or {@code end}).
         */
        private int text(char[] b, int i, int end) throws SourceException {
            while (i < end) {
                char c = b[i];
                if (c != '<') {
                    if (c == '\n' || c == '\r') {
                        newline(c, i > start ? b[i - 1] : last);
                    }
                    i++;
                    continue;
                }
                tokenLine = line;
                if (i + 1 < end && b[i + 1] != '!' && b[i + 1] != '?') {
                    quote = 0;
                    int j = tagEnd(b, i + 1, end);
                    if (j < end) {
                        if (j - i >= MAX_TOKEN_CHARS) {
                            tokenLength = j - i;
                            grow(1, "tag");
                        }
                        i = j + 1;
                        continue;
                    }
                    tokenLength = j - i;
                    grow(0, quote != 0 ? "attribute value" : "tag");
                    state = TAG;
                    return j;
                }
                tokenLength = 1;
                state = OPEN;
                return i + 1;
            }
            return i;
        }

        /** The position of the '>' that ends the tag (outside quotes), or {@code end}; updates {@link #quote}. */
        private int tagEnd(char[] b, int j, int end) {
            char q = quote;
            while (j < end) {
                char c = b[j];
                if (c <= '\'') {
                    if (c == '\n' || c == '\r') {
                        newline(c, j > start ? b[j - 1] : last);
                    } else if (q == 0 && (c == '"' || c == '\'')) {
                        q = c;
                    } else if (c == q) {
                        q = 0;
                    }
                } else if (c == '>' && q == 0) {
                    break;
                }
                j++;
            }
            quote = q;
            return j;
        }

        private void step(char c) throws SourceException {
            switch (state) {
                case OPEN -> {
                    grow(1, "tag");
                    if (c == '!') {
                        state = BANG;
                    } else if (c == '?') {
                        state = PI;
                        run = 0;
                    } else {
                        state = TAG;
                        quote = c == '"' || c == '\'' ? c : 0;
                        if (c == '>') {
                            state = TEXT;
                        }
                    }
                }
                case BANG -> {
                    grow(1, "declaration");
                    if (c == '-') {
                        state = BANG_DASH;
                    } else if (c == '[') {
                        state = CDATA_START;
                    } else {
                        state = DOCTYPE;
                        depth = 0;
                        quote = 0;
                        doctype(c);
                    }
                }
                case BANG_DASH -> {
                    grow(1, "comment");
                    state = c == '-' ? COMMENT : TAG;
                    run = 0;
                    quote = 0;
                }
                case COMMENT -> {
                    grow(1, "comment");
                    if (c == '-') {
                        run++;
                    } else {
                        if (c == '>' && run >= 2) {
                            state = TEXT;
                        }
                        run = 0;
                    }
                }
                case PI -> {
                    grow(1, "processing instruction");
                    if (c == '>' && run > 0) {
                        state = TEXT;
                    }
                    run = c == '?' ? 1 : 0;
                }
                case CDATA_START -> {
                    grow(1, "CDATA section");
                    if (c == '[') {
                        state = CDATA;
                        run = 0;
                    }
                }
                case CDATA -> {
                    grow(1, "CDATA section");
                    if (c == ']') {
                        run++;
                    } else {
                        if (c == '>' && run >= 2) {
                            state = TEXT;
                        }
                        run = 0;
                    }
                }
                case DOCTYPE -> {
                    grow(1, "DOCTYPE");
                    doctype(c);
                }
                default -> throw new IllegalStateException("state " + state);
            }
        }

        private void doctype(char c) {
            if (quote != 0) {
                if (c == quote) {
                    quote = 0;
                }
            } else if (c == '"' || c == '\'') {
                quote = c;
            } else if (c == '[') {
                depth++;
            } else if (c == ']') {
                depth--;
            } else if (c == '>' && depth <= 0) {
                state = TEXT;
            }
        }

        private void grow(int by, String what) throws SourceException {
            tokenLength += by;
            if (tokenLength > MAX_TOKEN_CHARS) {
                throw new SourceException(file, tokenLine, (what.startsWith("a") ? "an " : "a ") + what
                        + " (or the tag holding it) longer than "
                        + MAX_TOKEN_CHARS + " characters begins here; nothing this long is read", null);
            }
        }

        @Override
        public void close() throws IOException {
            in.close();
        }
    }
}
