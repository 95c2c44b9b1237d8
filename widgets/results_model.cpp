#include "widgets/results_model.h"

#include <QBrush>
#include <QColor>

namespace sinergia::widgets {

ResultsModel::ResultsModel(QObject* parent) : QAbstractTableModel(parent) {}

void ResultsModel::setRows(std::vector<ResultRow> rows)
{
    beginResetModel();
    m_rows = std::move(rows);
    endResetModel();
}

void ResultsModel::addRow(ResultRow row)
{
    beginInsertRows({}, int(m_rows.size()), int(m_rows.size()));
    m_rows.push_back(std::move(row));
    endInsertRows();
}

int ResultsModel::rowOfId(int id) const
{
    for (size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].id == id) return int(i);
    return -1;
}

int ResultsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : int(m_rows.size()); }
int ResultsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant ResultsModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_rows.size())) return {};
    const ResultRow& r = m_rows[size_t(index.row())];
    if (role == Qt::ForegroundRole && index.column() == Status)
        return QBrush(r.status == "exact" ? QColor(20, 130, 40) : QColor(190, 60, 30));
    if (role == Qt::TextAlignmentRole && index.column() >= Seed) return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::UserRole) return {};
    const bool raw = role == Qt::UserRole;
    switch (index.column()) {
    case Id: return r.id;
    case Status: return r.status;
    case Query: return r.query;
    case Planner: return r.planner;
    case Basis: return r.basis;
    case Seed: return r.seed;
    case Time: return raw ? QVariant(r.timeSeconds) : QVariant(QString::number(r.timeSeconds, 'f', 3));
    case Iterations: return r.iterations;
    case TreeNodes: return r.treeNodes;
    case Checks: return r.collisionChecks;
    case Length: return raw ? QVariant(r.lengthRad) : QVariant(QString::number(r.lengthRad, 'f', 3));
    case HumanLikeness:
        if (r.humanLikeness < 0) return raw ? QVariant(-1.0) : QVariant(QStringLiteral("–"));
        return raw ? QVariant(r.humanLikeness) : QVariant(QString::number(r.humanLikeness, 'f', 3));
    default: return {};
    }
}

QVariant ResultsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* names[] = {"#", "status", "query", "planner", "basis", "seed", "time [s]",
                                  "samples", "tree nodes", "checks", "length [rad]", "Q_P"};
    return section >= 0 && section < ColumnCount ? QVariant(tr(names[section])) : QVariant();
}

}  // namespace sinergia::widgets
