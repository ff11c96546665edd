/**
 * Tools shared by the modules of the learning architecture: {@link macs.ofai.tools.ParameterProvider},
 * the typed parameters of an LAModule config file (spec 3.2), and the deserialisation filter that
 * every RMI endpoint runs with (DESIGN.md section 9).
 */
package macs.ofai.tools;
