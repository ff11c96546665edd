package macs.ofai.learning.modules.management;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParser;
import javax.xml.parsers.SAXParserFactory;

import org.xml.sax.Attributes;
import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.ext.DefaultHandler2;

import macs.ofai.learning.io.xml.XmlSource;
import macs.ofai.tools.ParameterProvider;

/**
 * Reads an LAModule config file and validates it against the project's own copy of
 * {@code dtd/moduleConfig.dtd} (annex A.2), whether or not the file declares a DOCTYPE (the spec's
 * examples do not; where one is missing it is supplied on the file's first line, so line numbers
 * stay those of the file). Nothing is fetched: the only external entity resolved is the DTD, from
 * the class path; a file that declares entities or an internal DTD subset is refused.
 *
 * <p>The file is decoded as its XML declaration says (UTF-8 without one), strictly: bytes that are
 * not valid in that encoding are an error naming their line, never replacement characters
 * ({@link XmlSource}). It may hold at most {@link #MAX_BYTES} bytes.
 *
 * <p>Every error names the file and line, and where it concerns one parameter (a misspelt
 * {@code Partameter} element, say) that parameter's name.
 */
public final class ModuleConfigReader {

    static final String DTD_RESOURCE = "moduleConfig.dtd";

    /** The largest config file: 1 MiB (the spec's are a few hundred bytes; this keeps /dev/zero out). */
    public static final int MAX_BYTES = 1 << 20;
    private static final String DTD_SYSTEM_ID = "moduleConfig.dtd";

    private ModuleConfigReader() {
    }

    /** The DTD's text, as packaged. */
    static byte[] dtd() throws IOException {
        try (InputStream in = ModuleConfigReader.class.getResourceAsStream(DTD_RESOURCE)) {
            if (in == null) {
                throw new IOException("the DTD " + DTD_RESOURCE + " is missing from the class path");
            }
            return in.readAllBytes();
        }
    }

    /**
     * Reads and validates {@code file}.
     *
     * @throws ModuleConfigException naming file and line for anything unreadable, malformed or invalid
     */
    public static ModuleConfig read(Path file) throws ModuleConfigException {
        byte[] bytes;
        try (InputStream in = Files.newInputStream(file)) {
            bytes = in.readNBytes(MAX_BYTES + 1);
        } catch (NoSuchFileException e) {
            throw new ModuleConfigException(file + ": no such config file");
        } catch (IOException e) {
            throw new ModuleConfigException(file + ": cannot be read: " + e.getMessage(), e);
        }
        if (bytes.length > MAX_BYTES) {
            throw new ModuleConfigException(file + ": is larger than " + MAX_BYTES + " bytes, the most a config"
                    + " file may hold (is it a config file?)");
        }
        String text;
        try {
            text = XmlSource.decode(bytes, file.toString());
        } catch (XmlSource.SourceException e) {
            throw new ModuleConfigException(file + " line " + e.line() + ": " + e.problem(), e);
        }
        String withDoctype = withDoctype(text, file);
        Handler h = new Handler(file);
        try {
            SAXParser parser = newParser();
            InputSource src = new InputSource(new StringReader(withDoctype));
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
        return h.result();
    }

    private static SAXParser newParser() throws ParserConfigurationException, SAXException {
        SAXParserFactory f = SAXParserFactory.newInstance();
        f.setValidating(true);
        f.setNamespaceAware(false);
        f.setXIncludeAware(false);
        f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
        f.setFeature("http://xml.org/sax/features/external-general-entities", false);
        return f.newSAXParser();
    }

    /**
     * The file with {@code <!DOCTYPE LAModule SYSTEM "moduleConfig.dtd">} added on its first line
     * (after the XML declaration) where it has no DOCTYPE.
     */
    private static String withDoctype(String text, Path file) throws ModuleConfigException {
        String s = text;
        if (s.startsWith("\uFEFF")) {
            s = s.substring(1);
        }
        if (s.contains("<!DOCTYPE")) {
            return s;
        }
        String doctype = "<!DOCTYPE LAModule SYSTEM \"" + DTD_SYSTEM_ID + "\">";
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

    private static final class Handler extends DefaultHandler2 {
        private final Path file;
        private Locator locator;
        final List<String> errors = new ArrayList<>();
        private final Map<String, ParameterProvider.Value> params = new LinkedHashMap<>();
        private final StringBuilder text = new StringBuilder();
        private String type;
        private String host;
        private String id;
        private int typeLine;
        private int hostLine;
        private int idLine;
        private int elementLine;
        private int parametersLine;
        private String currentParameter;
        private int parameterLine;
        private boolean inExternalSubset;
        private String lastParameterName;

        Handler(Path file) {
            this.file = file;
        }

        @Override
        public void setDocumentLocator(Locator l) {
            locator = l;
        }

        @Override
        public InputSource resolveEntity(String name, String publicId, String baseURI, String systemId)
                throws SAXException, IOException {
            if (systemId != null && (systemId.equals(DTD_SYSTEM_ID) || systemId.endsWith("/" + DTD_SYSTEM_ID))) {
                InputSource s = new InputSource(new ByteArrayInputStream(dtd()));
                s.setSystemId(DTD_SYSTEM_ID);
                return s;
            }
            throw new SAXParseException("refusing external entity '" + systemId
                    + "': a config file may only name moduleConfig.dtd", locator);
        }

        @Override
        public InputSource resolveEntity(String publicId, String systemId) throws SAXException, IOException {
            return resolveEntity(null, publicId, null, systemId);
        }

        @Override
        public void startDTD(String name, String publicId, String systemId) throws SAXException {
            if (!"LAModule".equals(name)) {
                throw new SAXParseException("the DOCTYPE must be LAModule, not " + name, locator);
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
                throw new SAXParseException("a config file may not declare its own DTD (internal subset)", locator);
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
            throw new SAXParseException("a config file may not declare entities (" + name + ")", locator);
        }

        @Override
        public void externalEntityDecl(String name, String publicId, String systemId) throws SAXException {
            throw new SAXParseException("a config file may not declare entities (" + name + ")", locator);
        }

        @Override
        public void unparsedEntityDecl(String name, String publicId, String systemId, String notation)
                throws SAXException {
            throw new SAXParseException("a config file may not declare entities (" + name + ")", locator);
        }

        @Override
        public void startElement(String uri, String localName, String qName, Attributes atts) {
            text.setLength(0);
            elementLine = locator.getLineNumber();
            String name = atts.getValue("name");
            if (name != null) {
                lastParameterName = name;
            }
            if (qName.equals("Parameters")) {
                parametersLine = elementLine;
            }
            if (qName.equals("Parameter")) {
                currentParameter = name;
                parameterLine = elementLine;
            }
        }

        @Override
        public void characters(char[] ch, int start, int length) {
            text.append(ch, start, length);
        }

        @Override
        public void endElement(String uri, String localName, String qName) {
            String value = text.toString().strip();
            switch (qName) {
                case "Type" -> {
                    type = value.replaceAll("\\s+", ""); // the spec breaks long names over lines
                    typeLine = elementLine;
                }
                case "RegistryHost" -> {
                    host = value;
                    hostLine = elementLine;
                }
                case "ID" -> {
                    id = value;
                    idLine = elementLine;
                }
                case "Parameter" -> {
                    if (currentParameter != null) {
                        if (params.containsKey(currentParameter)) {
                            errors.add(file + " line " + parameterLine + ": parameter " + currentParameter
                                    + " is given twice (also on line " + params.get(currentParameter).line() + ")");
                        } else {
                            params.put(currentParameter, new ParameterProvider.Value(text.toString(), parameterLine));
                        }
                    }
                    currentParameter = null;
                }
                default -> {
                    // Parameters, LAModule, or an undeclared element already reported by validation
                }
            }
            text.setLength(0);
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
            // warnings (e.g. about the DTD) do not make a config invalid
        }

        String describe(SAXParseException e) {
            int line = e.getLineNumber();
            String msg = file + (line > 0 ? " line " + line : "") + ": " + e.getMessage();
            if (lastParameterName != null && e.getMessage() != null
                    && (e.getMessage().contains("Partameter") || e.getMessage().contains("Parameter")
                            || e.getMessage().contains("must be declared") || e.getMessage().contains("end-tag"))) {
                msg += " (parameter " + lastParameterName + ")";
            }
            return msg;
        }

        ModuleConfig result() throws ModuleConfigException {
            if (type == null || type.isEmpty()) {
                throw new ModuleConfigException(file + " line " + typeLine + ": Type is empty");
            }
            if (host == null || host.isEmpty()) {
                throw new ModuleConfigException(file + " line " + hostLine + ": RegistryHost is empty");
            }
            if (id == null || id.isEmpty() || id.contains("/")) {
                throw new ModuleConfigException(file + " line " + idLine + ": ID '" + id
                        + "' is empty or contains '/'");
            }
            return new ModuleConfig(file, type, typeLine, host, hostLine, id, idLine,
                    new ParameterProvider(params, file, type, id, host, parametersLine));
        }
    }
}
