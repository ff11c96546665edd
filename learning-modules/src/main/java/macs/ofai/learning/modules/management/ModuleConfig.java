package macs.ofai.learning.modules.management;

import java.nio.file.Path;

import macs.ofai.tools.ParameterProvider;

/**
 * One LAModule config file as read (spec 3.2, annex A.2): the module's Type, RegistryHost and ID
 * with the lines they are on, and its parameters.
 */
public record ModuleConfig(Path file, String type, int typeLine, String registryHost, int registryHostLine,
        String id, int idLine, ParameterProvider parameters) {

    /** "file line n: " for messages about the element on line {@code line}. */
    public String at(int line) {
        return file + (line > 0 ? " line " + line : "") + ": ";
    }
}
