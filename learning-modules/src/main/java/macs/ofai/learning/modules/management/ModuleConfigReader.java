package macs.ofai.learning.modules.management;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

import org.xml.sax.Attributes;
import org.xml.sax.SAXParseException;

import macs.ofai.tools.ParameterProvider;

/**
 * Reads an LAModule config file and validates it against the project's own copy of
 * {@code dtd/moduleConfig.dtd} (annex A.2), whether or not the file declares a DOCTYPE (the spec's
 * examples do not; where one is missing it is supplied on the file's first line, so line numbers
 * stay those of the file). Nothing is fetched: the only external entity resolved is the DTD, from
 * the class path; a file that declares entities or an internal DTD subset is refused.
 *
 * <p>Every error names the file and line, and where it concerns one parameter (a misspelt
 * {@code Partameter} element, say) that parameter's name.
 */
public final class ModuleConfigReader {

    static final String DTD_RESOURCE = "moduleConfig.dtd";

    /** The largest config file: 1 MiB ({@link ValidatingHandler#MAX_BYTES}). */
    public static final int MAX_BYTES = ValidatingHandler.MAX_BYTES;

    private ModuleConfigReader() {
    }

    /**
     * Reads and validates {@code file}.
     *
     * @throws ModuleConfigException naming file and line for anything unreadable, malformed or invalid
     */
    public static ModuleConfig read(Path file) throws ModuleConfigException {
        Handler h = new Handler(file);
        ValidatingHandler.parse(h);
        return h.result();
    }

    private static final class Handler extends ValidatingHandler {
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
        private String lastParameterName;
        private boolean inParameters;

        Handler(Path file) {
            super(file, "config file", "LAModule", DTD_RESOURCE);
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
                inParameters = true;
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
            if (qName.equals("Parameters")) {
                inParameters = false;
            }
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
        protected String describe(SAXParseException e) {
            String msg = super.describe(e);
            // where the parser is, not what its message says: inside <Parameters>, name the parameter
            if (inParameters && lastParameterName != null) {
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
