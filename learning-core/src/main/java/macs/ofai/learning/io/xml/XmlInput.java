package macs.ofai.learning.io.xml;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.xml.XMLConstants;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;

import macs.ofai.learning.data.PlainNumbers;
import macs.ofai.learning.io.StorageException;

/**
 * Walks an XML document element by element over the JDK's streaming (StAX) parser, with every
 * fault reported as a {@link StorageException} naming the file and line.
 *
 * <p>Safety: DTD processing is off, external entities are not supported, the resolver refuses
 * everything and no external DTD may be accessed, so nothing is ever fetched and no entity other
 * than XML's five predefined ones is expanded. A DOCTYPE is refused unless this input was opened
 * for one ({@link #open(Path, String, String)}), and then only in the exact form
 * {@code <!DOCTYPE root SYSTEM "…/name.dtd">}: a relative system ID ending in the expected DTD's
 * file name, no PUBLIC ID, no internal subset. The structure the DTD prescribes is then checked by
 * the caller through {@link #requireChild(String)} and {@link #requireEnd()}.
 *
 * <p>Navigation: {@link #enterRoot()} moves onto the root element. {@link #nextChild()} moves to
 * the next element start before the end of the element one is in (descending into the current
 * element where it was just entered) and returns false at that end. {@link #text()} reads the
 * text of the current element and moves to its end. So a reader of
 * {@code <A><B>1</B><C><D/></C></A>} does:
 * <pre>{@code
 * in.enterRoot();             // on <A>
 * in.requireChild("B"); long b = in.longText();
 * in.requireChild("C");
 *   in.requireChild("D"); in.skipElement();
 *   in.requireEnd();          // </C>
 * in.requireEnd();            // </A>
 * in.requireDocumentEnd();
 * }</pre>
 *
 * <p>Bounds: the document is decoded and bounded by {@link XmlSource} (encoding per the XML
 * declaration, invalid bytes an error naming the line, no attribute value, comment or other
 * token longer than {@link XmlSource#MAX_TOKEN_CHARS}), and no element's text is collected beyond
 * {@link #MAX_TEXT_CHARS} characters unless the reader asks for more: no input makes the reader
 * hold more than a few MiB beyond what the document's data need.
 *
 * <p>Not thread-safe; close it (or use try-with-resources).
 */
public final class XmlInput implements AutoCloseable {
    private static final Pattern DOCTYPE = Pattern.compile(
            "<!DOCTYPE\\s+([A-Za-z_][\\w.\\-]*)\\s+SYSTEM\\s+(\"([^\"]*)\"|'([^']*)')\\s*>");

    private final XMLStreamReader r;
    private final InputStream stream;
    private final String file;
    private final String doctypeRoot;
    private final String dtdName;
    private final StringBuilder buf = new StringBuilder(64);

    /**
     * The longest text of an element read by {@link #text()}: 1 Mi characters. Readers of elements
     * that hold more (arrays of numbers) say how much with {@link #text(StringBuilder, long)}.
     */
    public static final int MAX_TEXT_CHARS = 1 << 20;

    private XmlInput(InputStream stream, String file, String doctypeRoot, String dtdName) throws StorageException {
        this.stream = stream;
        this.file = file;
        this.doctypeRoot = doctypeRoot;
        this.dtdName = dtdName;
        try {
            this.r = factory().createXMLStreamReader(XmlSource.reader(stream, file));
        } catch (XmlSource.SourceException e) {
            throw new StorageException(file, e.line(), e.problem(), e);
        } catch (IOException e) {
            throw new StorageException(file, 1, "cannot be read: " + e.getMessage(), e);
        } catch (XMLStreamException e) {
            throw fault(e);
        }
    }

    /** One configured factory per thread: creating one per file costs more than a small file's parse. */
    private static final ThreadLocal<XMLInputFactory> FACTORY = ThreadLocal.withInitial(XmlInput::newFactory);

    private static XMLInputFactory factory() {
        return FACTORY.get();
    }

    private static XMLInputFactory newFactory() {
        // The JDK's own implementation, not whatever a jar on the class path registers.
        XMLInputFactory f = XMLInputFactory.newDefaultFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, Boolean.FALSE);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, Boolean.FALSE);
        f.setProperty(XMLInputFactory.IS_NAMESPACE_AWARE, Boolean.FALSE);
        f.setProperty(XMLInputFactory.IS_COALESCING, Boolean.FALSE);
        f.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
        f.setXMLResolver((publicID, systemID, baseURI, namespace) -> {
            throw new XMLStreamException("refusing to resolve external entity " + systemID);
        });
        return f;
    }

    /**
     * Opens {@code file}; a DOCTYPE in it is refused.
     *
     * @throws StorageException if the file is missing or unreadable
     */
    public static XmlInput open(Path file) throws StorageException {
        return open(file, null, null);
    }

    /**
     * Opens {@code file}, admitting {@code <!DOCTYPE doctypeRoot SYSTEM "…dtdName">} (and no
     * other DOCTYPE); a document without DOCTYPE is accepted too.
     *
     * @throws StorageException if the file is missing or unreadable
     */
    public static XmlInput open(Path file, String doctypeRoot, String dtdName) throws StorageException {
        InputStream in;
        try {
            in = Files.newInputStream(file);
        } catch (NoSuchFileException e) {
            throw new StorageException(file, "file does not exist", e);
        } catch (IOException e) {
            throw new StorageException(file, "cannot open: " + e, e);
        }
        try {
            return new XmlInput(in, file.toString(), doctypeRoot, dtdName);
        } catch (StorageException e) {
            closeQuietly(in);
            throw e;
        }
    }

    /**
     * Reads from {@code in} (closed by {@link #close()}), naming it {@code file} in errors;
     * {@code doctypeRoot} and {@code dtdName} as in {@link #open(Path, String, String)}, or null.
     */
    public static XmlInput of(InputStream in, String file, String doctypeRoot, String dtdName) throws StorageException {
        return new XmlInput(in, file, doctypeRoot, dtdName);
    }

    /** The file name used in errors. */
    public String file() {
        return file;
    }

    /** The current line (1-based), or -1 where unknown. */
    public int line() {
        Location l = r.getLocation();
        return l == null ? -1 : l.getLineNumber();
    }

    /** An exception naming the file and the current line. */
    public StorageException error(String message) {
        return new StorageException(file, line(), message);
    }

    /** An exception naming the file and the current line, with a cause. */
    public StorageException error(String message, Throwable cause) {
        return new StorageException(file, line(), message, cause);
    }

    private StorageException fault(XMLStreamException e) {
        XmlSource.SourceException source = sourceFault(e);
        if (source != null) {
            return new StorageException(file, source.line(), source.problem(), e);
        }
        Location l = e.getLocation();
        int line = l != null ? l.getLineNumber() : line();
        String msg = e.getMessage();
        if (msg != null) {
            int i = msg.indexOf("Message: ");
            if (i >= 0) {
                msg = msg.substring(i + 9);
            }
        }
        return new StorageException(file, line, "malformed XML: " + msg, e);
    }

    /** The bad bytes or oversized token behind a parser fault, if that is what it is. */
    private static XmlSource.SourceException sourceFault(Throwable e) {
        Throwable t = e;
        for (int i = 0; t != null && i < 16; i++) {
            if (t instanceof XmlSource.SourceException s) {
                return s;
            }
            Throwable nested = t instanceof XMLStreamException x ? x.getNestedException() : null;
            t = nested != null && nested != t ? nested : t.getCause();
        }
        return null;
    }

    private int next() throws StorageException {
        try {
            return r.next();
        } catch (XMLStreamException e) {
            throw fault(e);
        } catch (RuntimeException e) {
            // The JDK parser reports some faults unchecked (e.g. bad encodings).
            XmlSource.SourceException source = sourceFault(e);
            if (source != null) {
                throw new StorageException(file, source.line(), source.problem(), e);
            }
            throw new StorageException(file, line(), "malformed XML: " + e.getMessage(), e);
        }
    }

    /**
     * Reads the prolog and moves onto the root element; returns its name.
     *
     * @throws StorageException for malformed XML, a refused DOCTYPE, or no root element
     */
    public String enterRoot() throws StorageException {
        while (true) {
            int e;
            try {
                if (!r.hasNext()) {
                    throw error("no root element");
                }
            } catch (XMLStreamException ex) {
                throw fault(ex);
            }
            e = next();
            switch (e) {
                case XMLStreamConstants.DTD -> checkDoctype(r.getText());
                case XMLStreamConstants.START_ELEMENT -> {
                    return r.getLocalName();
                }
                case XMLStreamConstants.COMMENT, XMLStreamConstants.PROCESSING_INSTRUCTION,
                     XMLStreamConstants.SPACE, XMLStreamConstants.START_DOCUMENT -> {
                }
                case XMLStreamConstants.CHARACTERS -> {
                    if (!r.isWhiteSpace()) {
                        throw error("text before the root element");
                    }
                }
                case XMLStreamConstants.END_DOCUMENT -> throw error("no root element");
                default -> throw error("unexpected XML event " + e + " before the root element");
            }
        }
    }

    /**
     * Moves onto the root element and checks its name.
     *
     * @throws StorageException if the root is another element
     */
    public void enterRoot(String name) throws StorageException {
        String root = enterRoot();
        if (!root.equals(name)) {
            throw error("root element is <" + root + ">, expected <" + name + ">");
        }
    }

    private void checkDoctype(String text) throws StorageException {
        String t = text == null ? "" : text.strip();
        if (doctypeRoot == null) {
            throw error("a DOCTYPE is not allowed in this file (refused, nothing resolved): " + abbreviate(t));
        }
        Matcher m = DOCTYPE.matcher(t);
        if (!m.matches()) {
            throw error("refused DOCTYPE (only <!DOCTYPE " + doctypeRoot + " SYSTEM \"" + dtdName
                    + "\"> is accepted: no internal subset, no entity declarations, no PUBLIC ID;"
                    + " nothing was expanded or fetched): " + abbreviate(t));
        }
        String root = m.group(1);
        String system = m.group(3) != null ? m.group(3) : m.group(4);
        if (!root.equals(doctypeRoot)) {
            throw error("refused DOCTYPE: it names root " + root + ", expected " + doctypeRoot);
        }
        boolean relativeToOurDtd = system.equals(dtdName) || system.endsWith("/" + dtdName);
        if (!relativeToOurDtd || system.indexOf(':') >= 0 || system.indexOf('\\') >= 0
                || system.startsWith("/") || system.indexOf('%') >= 0) {
            throw error("refused DOCTYPE: system ID '" + system + "' is not a relative path to " + dtdName
                    + " (nothing was fetched; the file is checked against the program's own copy)");
        }
    }

    private static String abbreviate(String s) {
        return s.length() <= 120 ? s : s.substring(0, 117) + "...";
    }

    /** The name of the current element (at its start or end). */
    public String name() {
        return r.getLocalName();
    }

    /**
     * Moves to the next element start before the end of the element one is in.
     *
     * @return true on the start of a child element, false on the end of the enclosing element
     * @throws StorageException for malformed XML or non-white-space text between elements
     */
    public boolean nextChild() throws StorageException {
        while (true) {
            int e = next();
            switch (e) {
                case XMLStreamConstants.START_ELEMENT -> {
                    return true;
                }
                case XMLStreamConstants.END_ELEMENT -> {
                    return false;
                }
                case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA -> {
                    if (!r.isWhiteSpace()) {
                        throw error("unexpected text '" + abbreviate(r.getText().strip())
                                + "' where elements were expected");
                    }
                }
                case XMLStreamConstants.SPACE, XMLStreamConstants.COMMENT,
                     XMLStreamConstants.PROCESSING_INSTRUCTION -> {
                }
                case XMLStreamConstants.END_DOCUMENT -> throw error("unexpected end of document");
                case XMLStreamConstants.ENTITY_REFERENCE -> throw error("entity reference &"
                        + r.getLocalName() + "; refused (not expanded)");
                default -> throw error("unexpected XML event " + e);
            }
        }
    }

    /**
     * Moves to the next child, which must be {@code name}.
     *
     * @throws StorageException naming the element expected and the one found
     */
    public void requireChild(String name) throws StorageException {
        String parent = r.isStartElement() ? r.getLocalName() : null;
        if (!nextChild()) {
            throw error("missing <" + name + "> before </" + r.getLocalName() + ">");
        }
        if (!r.getLocalName().equals(name)) {
            throw error("expected <" + name + ">" + (parent != null ? " in <" + parent + ">" : "")
                    + ", found <" + r.getLocalName() + ">");
        }
    }

    /**
     * Moves to the end of the enclosing element, which must come next.
     *
     * @throws StorageException naming the unexpected element
     */
    public void requireEnd() throws StorageException {
        if (nextChild()) {
            throw error("unexpected element <" + r.getLocalName() + ">");
        }
    }

    /**
     * Checks that the current element (at its start) carries no attribute, as a DTD without
     * ATTLIST for it prescribes.
     *
     * @throws StorageException naming the first attribute
     */
    public void requireNoAttributes() throws StorageException {
        if (r.getAttributeCount() > 0) {
            throw error("<" + r.getLocalName() + "> has attribute '" + r.getAttributeLocalName(0)
                    + "', which the DTD does not declare");
        }
    }

    /** The value of attribute {@code name} of the current element, or null. */
    public String optionalAttribute(String name) {
        return r.getAttributeValue(null, name);
    }

    /**
     * The value of attribute {@code name} of the current element.
     *
     * @throws StorageException if it is absent
     */
    public String attribute(String name) throws StorageException {
        String v = r.getAttributeValue(null, name);
        if (v == null) {
            throw error("<" + r.getLocalName() + "> lacks attribute '" + name + "'");
        }
        return v;
    }

    /**
     * Appends the text of the current element (which must be at its start) to {@code into} and
     * moves to its end; exactly as written (white space kept, predefined entities replaced).
     *
     * @throws StorageException if the element has child elements or the XML is malformed
     */
    public void text(StringBuilder into) throws StorageException {
        text(into, MAX_TEXT_CHARS);
    }

    /**
     * As {@link #text(StringBuilder)}, for an element that may hold up to {@code maxChars}
     * characters (an array of numbers, say).
     *
     * @throws StorageException also if the text is longer
     */
    public void text(StringBuilder into, long maxChars) throws StorageException {
        String name = r.getLocalName();
        int line = line();
        long start = into.length();
        while (true) {
            int e = next();
            switch (e) {
                case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA, XMLStreamConstants.SPACE -> {
                    if (into.length() - start + r.getTextLength() > maxChars) {
                        throw new StorageException(file, line, "the text of <" + name + "> is longer than "
                                + maxChars + " characters, the most it may hold");
                    }
                    into.append(r.getTextCharacters(), r.getTextStart(), r.getTextLength());
                }
                case XMLStreamConstants.END_ELEMENT -> {
                    return;
                }
                case XMLStreamConstants.START_ELEMENT -> throw error("<" + name + "> may hold only text, found <"
                        + r.getLocalName() + ">");
                case XMLStreamConstants.COMMENT, XMLStreamConstants.PROCESSING_INSTRUCTION -> {
                }
                case XMLStreamConstants.ENTITY_REFERENCE -> throw error("entity reference &"
                        + r.getLocalName() + "; refused (not expanded)");
                default -> throw error("unexpected XML event " + e + " in <" + name + ">");
            }
        }
    }

    /** The text of the current element, exactly as written; moves to its end. */
    public String text() throws StorageException {
        buf.setLength(0);
        text(buf);
        return buf.toString();
    }

    /** The text of the current element, of at most {@code maxChars} characters; moves to its end. */
    public String text(long maxChars) throws StorageException {
        StringBuilder b = new StringBuilder();
        text(b, maxChars);
        return b.toString();
    }

    /**
     * The text of the current element as a long (white space around it ignored); moves to its end.
     *
     * @throws StorageException if it is not a decimal long
     */
    public long longText() throws StorageException {
        String name = r.getLocalName();
        buf.setLength(0);
        text(buf);
        return parseLong(buf, name);
    }

    /** Parses a decimal long from {@code s} (white space around it ignored), naming {@code element}. */
    public long parseLong(CharSequence s, String element) throws StorageException {
        int from = 0;
        int to = s.length();
        while (from < to && isSpace(s.charAt(from))) {
            from++;
        }
        while (to > from && isSpace(s.charAt(to - 1))) {
            to--;
        }
        try {
            return PlainNumbers.parseLong(s, from, to);
        } catch (NumberFormatException e) {
            throw error("<" + element + "> is not an integer (plain ASCII digits within the range of a long): '"
                    + abbreviate(s.toString().strip()) + "'");
        }
    }

    /**
     * The text of the current element as an int; moves to its end.
     *
     * @throws StorageException if it is not a decimal int
     */
    public int intText() throws StorageException {
        String name = r.getLocalName();
        long v = longText();
        if (v < Integer.MIN_VALUE || v > Integer.MAX_VALUE) {
            throw error("<" + name + "> is out of the int range: " + v);
        }
        return (int) v;
    }

    /**
     * The text of the current element as a double; moves to its end.
     *
     * @throws StorageException if it is not a number, or is NaN
     */
    public double doubleText() throws StorageException {
        String name = r.getLocalName();
        buf.setLength(0);
        text(buf);
        return parseDouble(buf, name);
    }

    /**
     * Parses a plain decimal number from {@code s} (white space around it ignored), naming
     * {@code element}: NaN, Infinity, overflowing literals, hexadecimal, Java suffixes and other
     * scripts' digits are refused ({@link PlainNumbers}).
     */
    public double parseDouble(CharSequence s, String element) throws StorageException {
        double d = PlainNumbers.parseDouble(s);
        if (Double.isNaN(d)) {
            String t = s.toString().strip();
            if (t.equals("NaN")) {
                throw error("<" + element + "> is NaN, which is not allowed");
            }
            if (PlainNumbers.isPlainDecimal(t)) {
                throw error("<" + element + "> is too large for a double: '" + abbreviate(t) + "'");
            }
            throw error("<" + element + "> is not a number: '" + abbreviate(t) + "' (plain decimal digits only)");
        }
        return d;
    }

    /**
     * The text of the current element as {@code true} or {@code false}; moves to its end.
     *
     * @throws StorageException otherwise
     */
    public boolean booleanText() throws StorageException {
        String name = r.getLocalName();
        String t = text().strip();
        return switch (t) {
            case "true" -> true;
            case "false" -> false;
            default -> throw error("<" + name + "> is not true or false: '" + abbreviate(t) + "'");
        };
    }

    /** Skips the current element (which must be at its start) and everything in it. */
    public void skipElement() throws StorageException {
        int depth = 1;
        while (depth > 0) {
            int e = next();
            if (e == XMLStreamConstants.START_ELEMENT) {
                depth++;
            } else if (e == XMLStreamConstants.END_ELEMENT) {
                depth--;
            } else if (e == XMLStreamConstants.END_DOCUMENT) {
                throw error("unexpected end of document");
            } else if (e == XMLStreamConstants.ENTITY_REFERENCE) {
                throw error("entity reference &" + r.getLocalName() + "; refused (not expanded)");
            }
        }
    }

    /**
     * Checks that nothing but white space, comments and processing instructions follows the root.
     *
     * @throws StorageException otherwise
     */
    public void requireDocumentEnd() throws StorageException {
        try {
            while (r.hasNext()) {
                int e = next();
                switch (e) {
                    case XMLStreamConstants.END_DOCUMENT -> {
                        return;
                    }
                    case XMLStreamConstants.SPACE, XMLStreamConstants.COMMENT,
                         XMLStreamConstants.PROCESSING_INSTRUCTION -> {
                    }
                    case XMLStreamConstants.CHARACTERS -> {
                        if (!r.isWhiteSpace()) {
                            throw error("text after the root element");
                        }
                    }
                    default -> throw error("content after the root element");
                }
            }
        } catch (XMLStreamException e) {
            throw fault(e);
        }
    }

    private static boolean isSpace(char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r';
    }

    @Override
    public void close() throws StorageException {
        try {
            r.close();
        } catch (XMLStreamException e) {
            // closing a parser fails only where the stream does; report it with the file
            throw new StorageException(file, -1, "cannot close: " + e.getMessage(), e);
        } finally {
            closeQuietly(stream);
        }
    }

    private static void closeQuietly(InputStream in) {
        try {
            in.close();
        } catch (IOException ignored) {
            // nothing was written: a failed close of an input loses nothing
        }
    }
}
