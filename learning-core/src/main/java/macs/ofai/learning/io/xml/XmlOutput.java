package macs.ofai.learning.io.xml;

import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import macs.ofai.learning.io.StorageException;

/**
 * Writes an XML document element by element, escaping text and attribute values and indenting
 * element-only content by two spaces. Text is written exactly: leading and trailing spaces, tabs
 * and line breaks survive a round trip (a carriage return is written as {@code &#13;} so that the
 * parser's line-end normalisation does not turn it into a line feed).
 *
 * <p>Characters XML 1.0 cannot represent at all (control characters other than tab, line feed and
 * carriage return; unpaired surrogates; U+FFFE, U+FFFF) are refused with a
 * {@link StorageException} naming the file, as is an element left open by {@link #finish()}.
 *
 * <p>Typical use by a writer of a derived object:
 * <pre>{@code
 * out.start("Node").attribute("id", "3");
 * out.element("TrajectoryID", node.trajectoryID());
 * out.element("Threshold", 0.25);
 * out.end();
 * }</pre>
 */
public final class XmlOutput {
    private final Writer w;
    private final String file;
    private final List<String> open = new ArrayList<>();
    private final List<Boolean> hasChildren = new ArrayList<>();
    private boolean startTagOpen;
    private final StringBuilder scratch = new StringBuilder(64);

    /**
     * @param w    where the document goes (its encoding must be UTF-8: the declaration says so)
     * @param file the name used in error messages
     */
    public XmlOutput(Writer w, String file) {
        this.w = w;
        this.file = file;
    }

    /** An output writing UTF-8 to {@code out} (buffer {@code out} yourself). */
    public static XmlOutput utf8(OutputStream out, String file) {
        return new XmlOutput(new OutputStreamWriter(out, StandardCharsets.UTF_8), file);
    }

    /** The file name used in error messages. */
    public String file() {
        return file;
    }

    /** Writes {@code <?xml version="1.0" encoding="UTF-8"?>} and a line break. */
    public XmlOutput declaration() throws IOException {
        w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        return this;
    }

    /** Writes {@code <!DOCTYPE root SYSTEM "systemId">} and a line break (no internal subset). */
    public XmlOutput doctype(String root, String systemId) throws IOException {
        checkName(root);
        if (systemId.indexOf('"') >= 0) {
            throw new StorageException(file, -1, "a system ID must not hold '\"': " + systemId);
        }
        w.write("<!DOCTYPE " + root + " SYSTEM \"" + systemId + "\">\n");
        return this;
    }

    /** Opens element {@code name}; attributes may follow until content is written. */
    public XmlOutput start(String name) throws IOException {
        checkName(name);
        closeStartTag();
        if (!open.isEmpty()) {
            hasChildren.set(hasChildren.size() - 1, Boolean.TRUE);
            newline(open.size());
        }
        w.write('<');
        w.write(name);
        open.add(name);
        hasChildren.add(Boolean.FALSE);
        startTagOpen = true;
        return this;
    }

    /** Adds an attribute to the element just opened. */
    public XmlOutput attribute(String name, String value) throws IOException {
        if (!startTagOpen) {
            throw new IllegalStateException(file + ": attribute '" + name + "' after the content of <"
                    + (open.isEmpty() ? "?" : open.get(open.size() - 1)) + ">");
        }
        checkName(name);
        w.write(' ');
        w.write(name);
        w.write("=\"");
        escape(value, true);
        w.write('"');
        return this;
    }

    /** Writes text into the open element, escaped. */
    public XmlOutput text(String s) throws IOException {
        if (open.isEmpty()) {
            throw new IllegalStateException(file + ": text outside the root element");
        }
        closeStartTag();
        escape(s, false);
        return this;
    }

    /** Closes the innermost open element. */
    public XmlOutput end() throws IOException {
        if (open.isEmpty()) {
            throw new IllegalStateException(file + ": no element is open");
        }
        String name = open.remove(open.size() - 1);
        boolean children = hasChildren.remove(hasChildren.size() - 1);
        if (startTagOpen) {
            w.write("/>");
            startTagOpen = false;
        } else {
            if (children) {
                newline(open.size());
            }
            w.write("</");
            w.write(name);
            w.write('>');
        }
        if (open.isEmpty()) {
            w.write('\n');
        }
        return this;
    }

    /** Writes {@code <name>text</name>}. */
    public XmlOutput element(String name, String text) throws IOException {
        start(name);
        closeStartTag();
        escape(text, false);
        return endInline(name);
    }

    /** Writes {@code <name>value</name>}. */
    public XmlOutput element(String name, long value) throws IOException {
        return element(name, Long.toString(value));
    }

    /** Writes {@code <name>value</name>}. */
    public XmlOutput element(String name, int value) throws IOException {
        return element(name, Integer.toString(value));
    }

    /** Writes {@code <name>true</name>} or {@code false}. */
    public XmlOutput element(String name, boolean value) throws IOException {
        return element(name, Boolean.toString(value));
    }

    /**
     * Writes {@code <name>value</name>} in the shortest form that reads back to the same double.
     *
     * @throws StorageException for NaN, which no reader accepts
     */
    public XmlOutput element(String name, double value) throws IOException {
        if (Double.isNaN(value)) {
            throw new StorageException(file, -1, "<" + name + ">: NaN cannot be stored");
        }
        return element(name, Double.toString(value));
    }

    private XmlOutput endInline(String name) throws IOException {
        open.remove(open.size() - 1);
        hasChildren.remove(hasChildren.size() - 1);
        w.write("</");
        w.write(name);
        w.write('>');
        if (open.isEmpty()) {
            w.write('\n');
        }
        return this;
    }

    /** The number of open elements. */
    public int depth() {
        return open.size();
    }

    /**
     * Checks that every element was closed and flushes.
     *
     * @throws StorageException if an element is still open
     */
    public void finish() throws IOException {
        if (!open.isEmpty()) {
            throw new StorageException(file, -1, "element <" + open.get(open.size() - 1) + "> left open");
        }
        w.flush();
    }

    /** Flushes what was written so far. */
    public void flush() throws IOException {
        w.flush();
    }

    private void closeStartTag() throws IOException {
        if (startTagOpen) {
            w.write('>');
            startTagOpen = false;
        }
    }

    private void newline(int depth) throws IOException {
        w.write('\n');
        for (int i = 0; i < depth; i++) {
            w.write("  ");
        }
    }

    private void escape(String s, boolean attribute) throws IOException {
        scratch.setLength(0);
        int bad = escape(s, attribute, scratch);
        if (bad >= 0) {
            throw new StorageException(file, -1, "character U+" + String.format("%04X", (int) s.charAt(bad))
                    + " at position " + bad + " cannot be stored in XML 1.0"
                    + (open.isEmpty() ? "" : " (in <" + open.get(open.size() - 1) + ">)"));
        }
        w.append(scratch);
    }

    /**
     * Appends {@code s} to {@code into} escaped for XML text ({@code attribute} false) or a
     * double-quoted attribute value: {@code & < >} always, {@code "} in attributes, carriage
     * return as {@code &#13;}, and in attributes tab and line feed as character references (which
     * attribute normalisation would otherwise turn into spaces).
     *
     * @return -1, or the index of the first character XML 1.0 cannot represent (then
     *         {@code into} holds a partial result)
     */
    public static int escape(CharSequence s, boolean attribute, StringBuilder into) {
        int n = s.length();
        for (int i = 0; i < n; i++) {
            char c = s.charAt(i);
            if (c >= 0x20 && c < 0xD800 && c != '<' && c != '&' && c != '>' && c != '"') {
                into.append(c);
                continue;
            }
            switch (c) {
                case '<' -> into.append("&lt;");
                case '&' -> into.append("&amp;");
                case '>' -> into.append("&gt;");
                case '"' -> into.append(attribute ? "&quot;" : "\"");
                case '\r' -> into.append("&#13;");
                case '\n' -> into.append(attribute ? "&#10;" : "\n");
                case '\t' -> into.append(attribute ? "&#9;" : "\t");
                default -> {
                    if (Character.isHighSurrogate(c) && i + 1 < n && Character.isLowSurrogate(s.charAt(i + 1))) {
                        into.append(c).append(s.charAt(++i));
                    } else if (c >= 0xE000 && c <= 0xFFFD) {
                        into.append(c);
                    } else {
                        return i;
                    }
                }
            }
        }
        return -1;
    }

    private void checkName(String name) {
        if (name == null || name.isEmpty()) {
            throw new IllegalArgumentException("an XML name must not be empty");
        }
        for (int i = 0; i < name.length(); i++) {
            char c = name.charAt(i);
            boolean ok = Character.isLetter(c) || c == '_' || c == ':'
                    || (i > 0 && (Character.isDigit(c) || c == '-' || c == '.'));
            if (!ok) {
                throw new IllegalArgumentException("'" + name + "' is not an XML name");
            }
        }
    }
}
