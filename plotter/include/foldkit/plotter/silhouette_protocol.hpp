// The bytes of the Silhouette (Graphtec GPGL) protocol that more than one part of foldkit
// speaks: the encoder writes them, the sender and the resume logic split on them, the decoder
// and the fake plotter read them. Named once here so that all of them agree (docs/plotters.md
// quotes the captures and drivers they come from).
#pragma once

#include <string_view>

namespace foldkit::plotter::gpgl {

// Every command, and every answer of the plotter, ends with ETX.
inline constexpr char kEtx = '\x03';
// Escape sequences: ESC then one byte. They are the sender's (never part of a job) and are
// answered at once, even while the plotter is cutting.
inline constexpr char kEsc = '\x1b';
inline constexpr char kStatusByte = '\x05';  // ESC ENQ: "what is your state?" (answered kStatus... ETX)
inline constexpr char kInitByte = '\x04';    // ESC EOT: initialise
inline constexpr std::string_view kStatusQuery = "\x1b\x05";
inline constexpr std::string_view kInitialize = "\x1b\x04";

// The first byte of the answer to a status query.
inline constexpr char kStatusReady = '0';
inline constexpr char kStatusMoving = '1';     // busy cutting
inline constexpr char kStatusNoMedia = '2';    // no sheet loaded
inline constexpr char kStatusPaused = '3';     // the pause button was pressed
inline constexpr char kStatusCancelled = '4';  // after power-up, or a job cancelled on the machine

// Commands (without their arguments and ETX).
inline constexpr std::string_view kModelQuery = "FG";            // answers the model and firmware
inline constexpr std::string_view kMarksAutoSearch = "TB123";    // optical registration-mark search
inline constexpr std::string_view kMarksManualSearch = "TB23,";  // manual (positioned) mark search
inline constexpr std::string_view kHome = "H";                   // older dialects' end of job
inline constexpr std::string_view kFeedOut = "SO0";              // feed the sheet out past the job
// The answer to a mark search: a space-padded number, 0 when the marks were found.
inline constexpr std::string_view kMarksFoundAnswer = "    0\x03";
inline constexpr std::string_view kMarksMissingAnswer = "    1\x03";

// Whether `command` starts a registration-mark search (the plotter answers it).
constexpr bool is_marks_search(std::string_view command) {
  return command.substr(0, kMarksAutoSearch.size()) == kMarksAutoSearch ||
         command.substr(0, kMarksManualSearch.size()) == kMarksManualSearch;
}

}  // namespace foldkit::plotter::gpgl
