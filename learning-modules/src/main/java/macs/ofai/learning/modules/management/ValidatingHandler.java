package macs.ofai.learning.modules.management;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParser;
import javax.xml.parsers.SAXParserFactory;

import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.ext.DefaultHandler2;

import macs.ofai.learning.io.xml.XmlSource;

/**
 * Reading of the project's XML files that are checked against one of its DTDs (the LAModule files
 * of annex A.2, the deployment files): the DTD is the project's own copy from the class path, found
 * whether or not the file declares a DOCTYPE (where one is missing it is supplied on the file's
 * first line, so line numbers stay those of the file); nothing else is fetched, and a file that
 * declares entities or an internal DTD subset is refused. The file is decoded as its XML
 * declaration says (UTF-8 without one), strictly: bytes that are not valid in that encoding are an
 * error naming their line, never replacement characters ({@link XmlSource}); it may hold at most
 * {@link #MAX_BYTES} bytes. Subclasses take the elements; every validation error is collected
 * with file and line.
 */
abstract class ValidatingHandler extends DefaultHandler2 {

    /** The largest file read: 1 MiB (the spec's configs are a few hundred bytes; this keeps /dev/zero out). */
    static final int MAX_BYTES = 1 << 20;

    protected final Path file;
    protected Locator locator;
    protected final List<String> errors = new ArrayList<>();
    private final String root;
    private final String dtd;
    private final String kind;
    private boolean inExternalSubset;

    /**
     * A handler of {@code file}, a {@code kind} of file ("config file") whose root element is
     * {@code root} and DTD {@code dtd} (a resource beside this class).
     */
    protected ValidatingHandler(Path file, String kind, String root, String dtd) {
        this.file = file;
        this.kind = kind;
        this.root = root;
        this.dtd = dtd;
    }

    /**
     * Reads, validates and hands {@code file} to {@code h}.
     *
     * @throws ModuleConfigException naming file and line for anything unreadable, malformed or invalid
     */
    static void parse(ValidatingHandler h) throws ModuleConfigException {
        Path file = h.file;
        byte[] bytes;
        try (InputStream in = Files.newInputStream(file)) {
            bytes = in.readNBytes(MAX_BYTES + 1);
        } catch (NoSuchFileException e) {
            throw new ModuleConfigException(file + ": no such " + h.kind);
        } catch (IOException e) {
            throw new ModuleConfigException(file + ": cannot be read: " + e.getMessage(), e);
        }
        if (bytes.length > MAX_BYTES) {
            throw new ModuleConfigException(file + ": is larger than " + MAX_BYTES + " bytes, the most a " + h.kind
                    + " may hold (is it one?)");
        }
        String text;
        try {
            text = XmlSource.decode(bytes, file.toString());
        } catch (XmlSource.SourceException e) {
            throw new ModuleConfigException(file + " line " + e.line() + ": " + e.problem(), e);
        }
        try {
            SAXParserFactory f = SAXParserFactory.newInstance();
            f.setValidating(true);
            f.setNamespaceAware(false);
            f.setXIncludeAware(false);
            f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            f.setFeature("http://xml.org/sax/features/external-general-entities", false);
            SAXParser parser = f.newSAXParser();
            InputSource src = new InputSource(new StringReader(h.withDoctype(text)));
            src.setSystemId(file.toAbsolutePath().toUri().toString());
            parser.setProperty("http://xml.org/sax/properties/lexical-handler", h);
            parser.setProperty("http://xml.org/sax/properties/declaration-handler", h);
            parser.getXMLReader().setEntityResolver(h);
            parser.getXMLReader().setErrorHandler(h);
            parser.getXMLReader().setContentHandler(h);
            parser.getXMLReader().setDTDHandler(h);
            parser.getXMLReader().parse(src);
        } catch (SAXParseException e) {
            throw new ModuleConfigException(h.describe(e), e);
        } catch (SAXException e) {
            throw new ModuleConfigException(file + ": " + e.getMessage(), e);
        } catch (IOException e) {
            throw new ModuleConfigException(file + ": cannot be read: " + e.getMessage(), e);
        } catch (ParserConfigurationException e) {
            throw new IllegalStateException("the JDK's SAX parser cannot be configured", e);
        }
        if (!h.errors.isEmpty()) {
            throw new ModuleConfigException(String.join("\n", h.errors));
        }
    }

    /** The DTD's text, as packaged. */
    final byte[] dtdBytes() throws IOException {
        try (InputStream in = ValidatingHandler.class.getResourceAsStream(dtd)) {
            if (in == null) {
                throw new IOException("the DTD " + dtd + " is missing from the class path");
            }
            return in.readAllBytes();
        }
    }

    /** The text with {@code <!DOCTYPE root SYSTEM "dtd">} added on its first line where it has no DOCTYPE. */
    private String withDoctype(String text) throws ModuleConfigException {
        String s = text;
        if (s.startsWith("\uFEFF")) {
            s = s.substring(1);
        }
        if (s.contains("<!DOCTYPE")) {
            return s;
        }
        String doctype = "<!DOCTYPE " + root + " SYSTEM \"" + dtd + "\">";
        if (s.startsWith("<?xml")) {
            int end = s.indexOf("?>");
            if (end < 0) {
                throw new ModuleConfigException(file + " line 1: unterminated XML declaration");
            }
            s = s.substring(0, end + 2) + doctype + s.substring(end + 2);
        } else {
            s = doctype + s;
        }
        return s;
    }

    /** "file line n: " for messages about the element on line {@code line}. */
    protected final String at(int line) {
        return file + (line > 0 ? " line " + line : "") + ": ";
    }

    /** The message of a parse error, with file and line. */
    protected String describe(SAXParseException e) {
        int line = e.getLineNumber();
        return file + (line > 0 ? " line " + line : "") + ": " + e.getMessage();
    }

    @Override
    public void setDocumentLocator(Locator l) {
        locator = l;
    }

    @Override
    public InputSource resolveEntity(String name, String publicId, String baseURI, String systemId)
            throws SAXException, IOException {
        if (systemId != null && (systemId.equals(dtd) || systemId.endsWith("/" + dtd))) {
            InputSource s = new InputSource(new ByteArrayInputStream(dtdBytes()));
            s.setSystemId(dtd);
            return s;
        }
        throw new SAXParseException("refusing external entity '" + systemId + "': the file may only name " + dtd,
                locator);
    }

    @Override
    public InputSource resolveEntity(String publicId, String systemId) throws SAXException, IOException {
        return resolveEntity(null, publicId, null, systemId);
    }

    @Override
    public void startDTD(String name, String publicId, String systemId) throws SAXException {
        if (!root.equals(name)) {
            throw new SAXParseException("the DOCTYPE must be " + root + ", not " + name, locator);
        }
    }

    @Override
    public void startEntity(String name) {
        if ("[dtd]".equals(name)) {
            inExternalSubset = true;
        }
    }

    @Override
    public void endEntity(String name) {
        if ("[dtd]".equals(name)) {
            inExternalSubset = false;
        }
    }

    private void declaration() throws SAXException {
        if (!inExternalSubset) {
            throw new SAXParseException("a " + kind + " may not declare its own DTD (internal subset)", locator);
        }
    }

    @Override
    public void elementDecl(String name, String model) throws SAXException {
        declaration();
    }

    @Override
    public void attributeDecl(String e, String a, String t, String mode, String value) throws SAXException {
        declaration();
    }

    @Override
    public void internalEntityDecl(String name, String value) throws SAXException {
        throw new SAXParseException("a " + kind + " may not declare entities (" + name + ")", locator);
    }

    @Override
    public void externalEntityDecl(String name, String publicId, String systemId) throws SAXException {
        throw new SAXParseException("a " + kind + " may not declare entities (" + name + ")", locator);
    }

    @Override
    public void unparsedEntityDecl(String name, String publicId, String systemId, String notation)
            throws SAXException {
        throw new SAXParseException("a " + kind + " may not declare entities (" + name + ")", locator);
    }

    @Override
    public void error(SAXParseException e) {
        errors.add(describe(e));
    }

    @Override
    public void fatalError(SAXParseException e) throws SAXException {
        throw e;
    }

    @Override
    public void warning(SAXParseException e) {
        // warnings (e.g. about the DTD) do not make a file invalid
    }
}
